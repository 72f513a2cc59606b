#include "engine/entropy/gaussian_entropy.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <tuple>

#include "engine/entropy/expected_entropy.h"

namespace amloc {
namespace {

// Returns `mass` scaled to sum 1 (unchanged when it sums to 0).
std::vector<double> Normalised(std::vector<double> mass) {
  double total = 0;
  for (double m : mass) total += m;
  if (total > 0) {
    for (double& m : mass) m /= total;
  }
  return mass;
}

// Returns the mixture's cells on free space, each cell once (overlapping
// components add their weights), in grid order.
std::vector<WeightedCell> DistinctFreeCells(std::vector<WeightedCell> cells,
                                            const GridMap& grid_map) {
  cells.erase(std::remove_if(cells.begin(), cells.end(),
                             [&](const WeightedCell& c) { return !grid_map.IsFree(c.ix, c.iy); }),
              cells.end());
  const auto key = [](const WeightedCell& c) { return std::tie(c.it, c.iy, c.ix); };
  std::sort(cells.begin(), cells.end(),
            [&](const WeightedCell& a, const WeightedCell& b) { return key(a) < key(b); });
  std::vector<WeightedCell> distinct;
  for (const WeightedCell& c : cells) {
    if (!distinct.empty() && key(distinct.back()) == key(c)) {
      distinct.back().weight += c.weight;
    } else {
      distinct.push_back(c);
    }
  }
  return distinct;
}

}  // namespace

std::string GaussianEstimate::Distrust(const GaussianTrust& trust) const {
  char reason[160];
  if (coverage < trust.min_coverage) {
    std::snprintf(reason, sizeof(reason),
                  "the mixture's %d cells hold %.1f%% of the belief (at least %.1f%% needed)",
                  cells, 100 * coverage, 100 * trust.min_coverage);
    return reason;
  }
  if (shape_gap > trust.max_shape_gap) {
    std::snprintf(reason, sizeof(reason),
                  "on its cells the mixture is %.3f nats from the belief (at most %.3f allowed)",
                  shape_gap, trust.max_shape_gap);
    return reason;
  }
  return "";
}

GaussianEstimate GaussianExpectedEntropies(const Belief& belief, double mass,
                                           const GridMap& grid_map, const SensorModel& model,
                                           const std::vector<int>& sensors, double prior_entropy,
                                           const MixtureParams& params) {
  GaussianEstimate estimate;
  const std::vector<WeightedCell> cells = DistinctFreeCells(
      SampleMixture(FitGaussianMixture(belief, params), grid_map.geometry, params), grid_map);
  estimate.cells = static_cast<int>(cells.size());
  double covered = 0;
  for (const WeightedCell& c : cells) covered += belief.At(c.it, c.iy, c.ix);
  estimate.coverage = mass > 0 ? covered / mass : 0;
  const int bins = model.likelihood.num_bins();
  for (int k : sensors) {
    if (cells.empty()) {
      estimate.expected_entropy.push_back(prior_entropy);
      continue;
    }
    std::vector<double> by_mixture(bins, 0.0), by_belief(bins, 0.0);
    for (const WeightedCell& c : cells) {
      const int bin = model.tables->ExpectedBin(k, c.it, c.iy, c.ix);
      by_mixture[bin] += c.weight;
      by_belief[bin] += belief.At(c.it, c.iy, c.ix);
    }
    const double information = MutualInformation(Normalised(by_mixture), model.likelihood);
    const double own = MutualInformation(Normalised(by_belief), model.likelihood);
    estimate.expected_entropy.push_back(prior_entropy - information);
    estimate.shape_gap = std::max(estimate.shape_gap, std::fabs(information - own));
  }
  return estimate;
}

}  // namespace amloc
