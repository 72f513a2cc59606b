#include "engine/nav/occupancy.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <tuple>

#include "engine/filter/pose_estimate.h"

namespace amloc {

TargetGrid::TargetGrid(double spacing, double reach) : spacing_(spacing) {
  const int half = std::max(1, static_cast<int>(std::lround(reach / spacing)));
  n_ = 2 * half + 1;
  center_ = half;
}

OccupancyField::OccupancyField(const GridMap& grid_map, const OccupancyFieldParams& params) {
  const GridGeometry& g = grid_map.geometry;
  nx_ = g.nx();
  ny_ = g.ny();
  origin_x_ = g.origin_x();
  origin_y_ = g.origin_y();
  inv_res_ = 1.0 / g.xy_res();
  values_.assign(static_cast<std::size_t>(nx_) * ny_, 1.0f);
  const double res = g.xy_res();
  const double outer = params.blocked_radius + std::max(0.0, params.ramp);
  // Cells farther than this many cells away cannot bring the clearance below `outer`.
  const int window = static_cast<int>(std::ceil(outer / res + 0.5)) + 1;
  tbb::parallel_for(0, ny_, [&](int iy) {
    for (int ix = 0; ix < nx_; ++ix) {
      if (!grid_map.IsFree(ix, iy)) continue;  // stays 1
      double nearest2 = 1e30;
      for (int dy = -window; dy <= window; ++dy) {
        for (int dx = -window; dx <= window; ++dx) {
          const int x = ix + dx, y = iy + dy;
          const bool blocked = x < 0 || y < 0 || x >= nx_ || y >= ny_ || !grid_map.IsFree(x, y);
          if (blocked) nearest2 = std::min(nearest2, static_cast<double>(dx * dx + dy * dy));
        }
      }
      const double clearance = std::sqrt(nearest2) * res - 0.5 * res;
      double p;
      if (clearance < params.blocked_radius) {
        p = 1;
      } else if (params.ramp <= 0 || clearance >= outer) {
        p = 0;
      } else {
        p = (outer - clearance) / params.ramp;
      }
      values_[static_cast<std::size_t>(iy) * nx_ + ix] = static_cast<float>(p);
    }
  });
}

std::vector<WeightedPose> SignificantBeliefPoses(const Belief& belief,
                                                 const SignificantMassParams& params) {
  const GridGeometry& g = belief.geometry();
  const float peak = belief.data()[PeakIndex(belief)];
  if (peak <= 0) return {};
  struct Cell {
    float value;
    int it, iy, ix;
  };
  std::vector<Cell> cells;
  double total = 0;
  const float floor = static_cast<float>(params.min_relative) * peak;
  for (int it = 0; it < g.ntheta(); ++it) {
    for (int iy = 0; iy < g.ny(); ++iy) {
      const float* row = belief.Row(it, iy);
      for (int ix = 0; ix < g.nx(); ++ix) {
        if (row[ix] > 0 && row[ix] >= floor) {
          cells.push_back(Cell{row[ix], it, iy, ix});
          total += row[ix];
        }
      }
    }
  }
  std::sort(cells.begin(), cells.end(), [](const Cell& a, const Cell& b) {
    if (a.value != b.value) return a.value > b.value;
    return std::tie(a.it, a.iy, a.ix) < std::tie(b.it, b.iy, b.ix);
  });
  std::vector<WeightedPose> poses;
  double kept = 0;
  for (const Cell& c : cells) {
    if (poses.size() >= params.max_cells || kept >= params.mass_fraction * total) break;
    poses.push_back(
        WeightedPose{g.CellCenterX(c.ix), g.CellCenterY(c.iy), g.BinTheta(c.it), c.value, 0});
    kept += c.value;
  }
  for (WeightedPose& p : poses) p.weight /= kept;
  return poses;
}

std::vector<WeightedPose> MixturePoses(const std::vector<GaussianComponent>& mixture,
                                       bool unscented) {
  std::vector<WeightedPose> poses;
  for (std::size_t c = 0; c < mixture.size(); ++c) {
    const GaussianComponent& g = mixture[c];
    const int id = static_cast<int>(c);
    if (!unscented) {
      poses.push_back(WeightedPose{g.mean.x(), g.mean.y(), g.mean.z(), g.weight, id});
      continue;
    }
    poses.push_back(WeightedPose{g.mean.x(), g.mean.y(), g.mean.z(), 0.25 * g.weight, id});
    const Eigen::Matrix3d l = g.covariance.llt().matrixL();
    for (int axis = 0; axis < 3; ++axis) {
      for (double sign : {-2.0, 2.0}) {
        const Eigen::Vector3d p = g.mean + sign * l.col(axis);
        poses.push_back(WeightedPose{p.x(), p.y(), p.z(), 0.125 * g.weight, id});
      }
    }
  }
  return poses;
}

std::vector<float> ExpectedOccupancy(const std::vector<WeightedPose>& poses,
                                     const OccupancyField& field, const TargetGrid& targets) {
  const int n = targets.n();
  std::vector<float> out(targets.size(), 1.0f);
  double total = 0;
  for (const WeightedPose& p : poses) total += p.weight;
  if (!(total > 0)) return out;
  struct Frame {
    double x, y, c, s, w;
  };
  std::vector<Frame> frames;
  frames.reserve(poses.size());
  for (const WeightedPose& p : poses) {
    if (p.weight > 0) {
      frames.push_back(Frame{p.x, p.y, std::cos(p.theta), std::sin(p.theta), p.weight / total});
    }
  }
  tbb::parallel_for(tbb::blocked_range<int>(0, n), [&](const tbb::blocked_range<int>& range) {
    std::vector<double> row(static_cast<std::size_t>(n));
    for (int il = range.begin(); il != range.end(); ++il) {
      std::fill(row.begin(), row.end(), 0.0);
      const double left = targets.Left(il);
      for (const Frame& f : frames) {
        // Along a row of targets the world point advances by a fixed step.
        const double step_x = f.c * targets.spacing(), step_y = f.s * targets.spacing();
        double x = f.x + f.c * targets.Ahead(0) - f.s * left;
        double y = f.y + f.s * targets.Ahead(0) + f.c * left;
        for (int ia = 0; ia < n; ++ia, x += step_x, y += step_y) row[ia] += f.w * field.At(x, y);
      }
      for (int ia = 0; ia < n; ++ia) out[targets.Index(ia, il)] = static_cast<float>(row[ia]);
    }
  });
  return out;
}

}  // namespace amloc
