#include "engine/entropy/gaussian_mixture.h"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>

#include "engine/filter/pose_estimate.h"
#include "engine/grid/belief_window.h"

namespace amloc {
namespace {

// Candidates beyond this many (the strongest kept) cannot change which m maxima
// are chosen in practice and would only cost time on a spread belief.
constexpr std::size_t kMaxCandidates = 4096;

struct Candidate {
  float value;
  int it, iy, ix;
};

int WrapBin(int it, int n) { return ((it % n) + n) % n; }

// Returns whether cell (it, iy, ix) is at least as large as its 26 neighbours.
bool IsLocalMaximum(const Belief& belief, int it, int iy, int ix) {
  const GridGeometry& g = belief.geometry();
  const float v = belief.At(it, iy, ix);
  for (int dt = -1; dt <= 1; ++dt) {
    const int t = WrapBin(it + dt, g.ntheta());
    for (int dy = -1; dy <= 1; ++dy) {
      for (int dx = -1; dx <= 1; ++dx) {
        const int y = iy + dy, x = ix + dx;
        if ((dt | dy | dx) == 0 || y < 0 || x < 0 || y >= g.ny() || x >= g.nx()) continue;
        if (belief.At(t, y, x) > v) return false;
      }
    }
  }
  return true;
}

// Fits one Gaussian to the mass within the merge radii of cell `seed`.
GaussianComponent FitAround(const Belief& belief, const Candidate& seed,
                            const MixtureParams& params) {
  const GridGeometry& g = belief.geometry();
  // Offsets from the seed; θ as the signed bin difference, so angles average on the circle.
  const WindowMoments m =
      MomentsAroundCell(belief, seed.it, seed.iy, seed.ix, params.merge_radius_xy,
                        params.merge_radius_theta, WindowShape::kSquare);
  const Eigen::Vector3d mean = m.Mean();
  GaussianComponent c;
  c.weight = m.mass;
  c.covariance = m.Covariance();
  // Floor the spread at a quarter cell and bin, so the covariance is invertible and
  // a one-cell mode stays (almost all) in its cell when the mixture is sampled.
  const Eigen::Vector3d floor(std::pow(0.25 * g.xy_res(), 2), std::pow(0.25 * g.xy_res(), 2),
                              std::pow(0.25 * g.theta_res(), 2));
  c.covariance += floor.asDiagonal();
  c.mean = Eigen::Vector3d(g.CellCenterX(seed.ix) + mean.x(), g.CellCenterY(seed.iy) + mean.y(),
                           g.BinTheta(seed.it) + mean.z());
  return c;
}

}  // namespace

std::vector<GaussianComponent> FitGaussianMixture(const Belief& belief,
                                                  const MixtureParams& params) {
  const GridGeometry& g = belief.geometry();
  const float peak = belief.data()[PeakIndex(belief)];
  if (peak <= 0) return {};
  const float threshold = static_cast<float>(params.threshold) * peak;
  std::vector<Candidate> candidates;
  for (int it = 0; it < g.ntheta(); ++it) {
    for (int iy = 0; iy < g.ny(); ++iy) {
      const float* row = belief.Row(it, iy);
      for (int ix = 0; ix < g.nx(); ++ix) {
        if (row[ix] >= threshold && row[ix] > 0 && IsLocalMaximum(belief, it, iy, ix)) {
          candidates.push_back(Candidate{row[ix], it, iy, ix});
        }
      }
    }
  }
  // Strongest first; ties in index order, so the result is deterministic.
  const auto stronger = [](const Candidate& a, const Candidate& b) {
    if (a.value != b.value) return a.value > b.value;
    return std::tie(a.it, a.iy, a.ix) < std::tie(b.it, b.iy, b.ix);
  };
  if (candidates.size() > kMaxCandidates) {
    std::nth_element(candidates.begin(), candidates.begin() + kMaxCandidates, candidates.end(),
                     stronger);
    candidates.resize(kMaxCandidates);
  }
  std::sort(candidates.begin(), candidates.end(), stronger);
  std::vector<Candidate> seeds;
  for (const Candidate& c : candidates) {
    if (static_cast<int>(seeds.size()) >= params.components) break;
    const bool merged = std::any_of(seeds.begin(), seeds.end(), [&](const Candidate& s) {
      const double dxy = std::hypot(c.ix - s.ix, c.iy - s.iy) * g.xy_res();
      const int dt = std::abs(WrapBin(c.it - s.it + g.ntheta() / 2, g.ntheta()) - g.ntheta() / 2);
      return dxy <= params.merge_radius_xy && dt * g.theta_res() <= params.merge_radius_theta;
    });
    if (!merged) seeds.push_back(c);
  }
  std::vector<GaussianComponent> mixture;
  double total = 0;
  for (const Candidate& seed : seeds) {
    mixture.push_back(FitAround(belief, seed, params));
    total += mixture.back().weight;
  }
  for (GaussianComponent& c : mixture) c.weight /= total;
  return mixture;
}

std::vector<WeightedCell> SampleMixture(const std::vector<GaussianComponent>& mixture,
                                        const GridGeometry& geometry, const MixtureParams& params) {
  std::vector<WeightedCell> cells;
  const double res = geometry.xy_res(), dtheta = geometry.theta_res();
  for (const GaussianComponent& c : mixture) {
    const Eigen::Matrix3d information = c.covariance.inverse();
    const auto half_width = [&](int axis, double cell) {
      const int h = static_cast<int>(
          std::ceil(params.sample_sigmas * std::sqrt(c.covariance(axis, axis)) / cell));
      return std::min(h, params.max_half_width);
    };
    const int hx = half_width(0, res), hy = half_width(1, res), ht = half_width(2, dtheta);
    const int cx = geometry.ColumnOf(c.mean.x()), cy = geometry.RowOf(c.mean.y());
    const int ct = geometry.BinOf(c.mean.z());
    if (cx < 0 || cy < 0) continue;
    std::vector<WeightedCell> own;
    double own_total = 0;
    for (int dt = -ht; dt <= ht; ++dt) {
      const int it = ((ct + dt) % geometry.ntheta() + geometry.ntheta()) % geometry.ntheta();
      for (int iy = std::max(0, cy - hy); iy <= std::min(geometry.ny() - 1, cy + hy); ++iy) {
        for (int ix = std::max(0, cx - hx); ix <= std::min(geometry.nx() - 1, cx + hx); ++ix) {
          const Eigen::Vector3d offset(geometry.CellCenterX(ix) - c.mean.x(),
                                       geometry.CellCenterY(iy) - c.mean.y(),
                                       WrapAngle(geometry.BinTheta(it) - c.mean.z()));
          const double density = std::exp(-0.5 * offset.dot(information * offset));
          own.push_back(WeightedCell{it, iy, ix, density});
          own_total += density;
        }
      }
    }
    // Each component keeps its share of the mixture, whatever its cell count.
    for (WeightedCell& cell : own) {
      cell.weight *= c.weight / own_total;
      cells.push_back(cell);
    }
  }
  double total = 0;
  for (const WeightedCell& cell : cells) total += cell.weight;
  for (WeightedCell& cell : cells) cell.weight /= total;
  return cells;
}

}  // namespace amloc
