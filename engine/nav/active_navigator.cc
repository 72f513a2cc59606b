#include "engine/nav/active_navigator.h"

#include <tbb/parallel_for.h>

#include <cmath>

#include "engine/common/stopwatch.h"

namespace amloc {

namespace {

// Returns whether (ahead, left) lies within stall_target_radius of a stalled target.
bool NearStalledTarget(const std::vector<NavStall>& stalls, double ahead, double left,
                       const NavParams& params) {
  for (const NavStall& s : stalls) {
    if (std::hypot(ahead - s.target_ahead, left - s.target_left) <= params.stall_target_radius) {
      return true;
    }
  }
  return false;
}

}  // namespace

std::string OccupancyMethodName(OccupancyMethod method) {
  return NameOf(method, kOccupancyMethodNames);
}

NavDecision DecideTarget(const Belief& belief, const GridMap& grid_map, const OccupancyField& field,
                         const SensorModel& model, const OdometryNoise& noise,
                         const NavParams& params, const std::vector<NavStall>& stalls) {
  const Stopwatch total;
  NavDecision d;
  d.targets = TargetGrid(params.target_spacing, params.target_reach);
  const TargetGrid& t = d.targets;
  d.mixture = FitGaussianMixture(belief, params.mixture);
  d.fit_ms = total.Milliseconds();

  Stopwatch stage;
  const std::vector<WeightedPose> poses = params.occupancy_method == OccupancyMethod::kExact
                                              ? SignificantBeliefPoses(belief, params.significant)
                                              : MixturePoses(d.mixture, /*unscented=*/true);
  d.occupancy = ExpectedOccupancy(poses, field, t);
  d.occupancy_ms = stage.Milliseconds();

  stage.Restart();
  d.cost = ComputePathCosts(d.occupancy, t, params.cost);
  d.cost_ms = stage.Milliseconds();

  stage.Restart();
  d.expected_entropy.assign(t.size(), std::nanf(""));
  d.objective.assign(t.size(), std::nanf(""));
  if (d.mixture.empty()) {
    d.total_ms = total.Milliseconds();
    return d;
  }
  const MixtureScanEntropy estimator(d.mixture, model, grid_map, field, noise, params.entropy);
  d.prior_entropy = estimator.PriorEntropy();
  // Candidates: reachable, probably free, far enough, on the stride lattice through the origin.
  std::vector<std::size_t> candidates;
  const int stride = std::max(1, params.entropy_stride);
  for (int il = t.center() % stride; il < t.n(); il += stride) {
    for (int ia = t.center() % stride; ia < t.n(); ia += stride) {
      const std::size_t i = t.Index(ia, il);
      if (!std::isfinite(d.cost[i]) || d.occupancy[i] > params.max_target_occupancy) continue;
      if (std::hypot(t.Ahead(ia), t.Left(il)) < params.min_target_distance) continue;
      if (NearStalledTarget(stalls, t.Ahead(ia), t.Left(il), params)) continue;
      candidates.push_back(i);
    }
  }
  tbb::parallel_for(std::size_t{0}, candidates.size(), [&](std::size_t c) {
    const std::size_t i = candidates[c];
    const int ia = static_cast<int>(i % t.n()), il = static_cast<int>(i / t.n());
    d.expected_entropy[i] = static_cast<float>(estimator.Evaluate(t.Ahead(ia), t.Left(il)));
  });
  d.entropy_ms = stage.Milliseconds();
  d.evaluated = static_cast<int>(candidates.size());
  // Eq. 9, ties to the lowest index.
  for (std::size_t i : candidates) {
    if (!std::isfinite(d.expected_entropy[i])) continue;
    const double objective = d.expected_entropy[i] + params.alpha * d.cost[i];
    d.objective[i] = static_cast<float>(objective);
    if (!d.found || objective < d.best_objective) {
      d.found = true;
      d.best_objective = objective;
      d.best_ia = static_cast<int>(i % t.n());
      d.best_il = static_cast<int>(i / t.n());
    }
  }
  if (d.found) {
    const std::size_t i = t.Index(d.best_ia, d.best_il);
    d.ahead = t.Ahead(d.best_ia);
    d.left = t.Left(d.best_il);
    d.best_expected_entropy = d.expected_entropy[i];
    d.best_cost = d.cost[i];
    d.path = HillClimbPath(d.cost, d.occupancy, t, params.cost, d.best_ia, d.best_il);
  }
  d.total_ms = total.Milliseconds();
  return d;
}

}  // namespace amloc
