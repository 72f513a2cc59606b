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

// Returns the seconds the rate's time model gives a drive of `length` metres after
// a turn of `turn` radians, crossing `occupancy_cost` of eq. 8's occupancy part.
double DriveSeconds(double length, double turn, double occupancy_cost,
                    const InformationRateParams& rate) {
  return length / rate.cruise_speed + turn / rate.turn_rate +
         rate.seconds_per_occupancy_cost * occupancy_cost;
}

// Returns the seconds to reach target (ia, il) of `d`: its cost-optimal path's
// length at the cruise speed and the turn toward it at the turn rate.
double TravelSeconds(const NavDecision& d, const NavParams& params, int ia, int il) {
  const TargetGrid& t = d.targets;
  const std::vector<TargetIndex> path = HillClimbPath(d.cost, d.occupancy, t, params.cost, ia, il);
  double length = 0;
  for (std::size_t k = 1; k < path.size(); ++k) {
    length += t.spacing() * std::hypot(path[k].ia - path[k - 1].ia, path[k].il - path[k - 1].il);
  }
  const double turn = std::abs(std::atan2(t.Left(il), t.Ahead(ia)));
  const double occupancy_cost =
      std::max(0.0, d.cost[t.Index(ia, il)] - params.cost.travel_cost_per_m * length);
  return DriveSeconds(length, turn, occupancy_cost, params.rate);
}

// Returns the seconds to drive straight on from `a` to `b` (robot frame), turning
// at a from the heading it arrived with, and the leg's occupancy part as in
// TravelSeconds; infinity when a point of the leg is blocked or off the grid.
double LegSeconds(const NavDecision& d, const NavParams& params, const ScanStop& a,
                  const ScanStop& b) {
  const TargetGrid& t = d.targets;
  const double length = std::hypot(b.ahead - a.ahead, b.left - a.left);
  const int steps = std::max(1, static_cast<int>(std::ceil(length / t.spacing())));
  double occupancy_cost = 0;
  for (int k = 1; k <= steps; ++k) {
    const double f = static_cast<double>(k) / steps;
    const int ia = t.center() +
                   static_cast<int>(std::lround((a.ahead + f * (b.ahead - a.ahead)) / t.spacing()));
    const int il =
        t.center() + static_cast<int>(std::lround((a.left + f * (b.left - a.left)) / t.spacing()));
    if (ia < 0 || il < 0 || ia >= t.n() || il >= t.n()) return kUnreachable;
    const double p = d.occupancy[t.Index(ia, il)];
    if (!(p < params.cost.blocked_occupancy)) return kUnreachable;
    occupancy_cost += length / steps * params.cost.occupancy_cost_per_m * p;
  }
  const double arrival = std::atan2(a.left, a.ahead);
  const double turn = std::abs(WrapAngle(std::atan2(b.left - a.left, b.ahead - a.ahead) - arrival));
  return DriveSeconds(length, turn, occupancy_cost, params.rate);
}

// With a horizon of two, replaces the target chosen by its rate in `d` by the
// first target of the pair of the highest information rate when that beats
// d.best_rate; `travel` holds each candidate's T(a).
void ChoosePairByInformationRate(const MixtureScanEntropy& estimator,
                                 const std::vector<std::size_t>& candidates,
                                 const std::vector<double>& travel, const NavParams& params,
                                 NavDecision& d) {
  const TargetGrid& t = d.targets;
  const InformationRateParams& rate = params.rate;
  // The first stops: the candidates of the highest single rates.
  std::vector<std::size_t> order;
  for (std::size_t c = 0; c < candidates.size(); ++c) {
    if (std::isfinite(d.rate[candidates[c]])) order.push_back(c);
  }
  const std::size_t firsts = std::min<std::size_t>(order.size(), std::max(0, rate.first_stops));
  std::partial_sort(order.begin(), order.begin() + firsts, order.end(),
                    [&](std::size_t x, std::size_t y) {
                      const float rx = d.rate[candidates[x]], ry = d.rate[candidates[y]];
                      return rx > ry || (rx == ry && x < y);
                    });
  order.resize(firsts);
  // The second stops: every second_stride-th candidate each way.
  const int stride = std::max(1, params.entropy_stride) * std::max(1, rate.second_stride);
  std::vector<std::size_t> seconds;
  for (std::size_t i : candidates) {
    const int ia = static_cast<int>(i % t.n()), il = static_cast<int>(i / t.n());
    if ((ia - t.center()) % stride == 0 && (il - t.center()) % stride == 0) seconds.push_back(i);
  }
  const auto stop_of = [&](std::size_t i) {
    return ScanStop{t.Ahead(static_cast<int>(i % t.n())), t.Left(static_cast<int>(i / t.n()))};
  };
  std::vector<double> pair_rate(firsts * seconds.size(), -1);
  tbb::parallel_for(std::size_t{0}, pair_rate.size(), [&](std::size_t k) {
    const std::size_t c = order[k / seconds.size()];
    const ScanStop a = stop_of(candidates[c]), b = stop_of(seconds[k % seconds.size()]);
    if (std::hypot(b.ahead - a.ahead, b.left - a.left) < params.min_target_distance) return;
    const double leg = LegSeconds(d, params, a, b);
    if (!std::isfinite(leg)) return;
    const double gain = d.stay_expected_entropy - estimator.BetweenAfterScans({a, b});
    if (!(gain >= rate.min_gain)) return;
    pair_rate[k] = gain / (2 * rate.overhead_s + travel[c] + leg);
  });
  double best = d.best_rate;
  std::size_t chosen = pair_rate.size();
  for (std::size_t k = 0; k < pair_rate.size(); ++k) {
    if (pair_rate[k] > best) {
      best = pair_rate[k];
      chosen = k;
    }
  }
  if (chosen == pair_rate.size()) return;
  const std::size_t c = order[chosen / seconds.size()];
  const std::size_t i = candidates[c];
  const ScanStop then = stop_of(seconds[chosen % seconds.size()]);
  d.best_rate = best;
  d.best_travel_s = travel[c];
  d.best_ia = static_cast<int>(i % t.n());
  d.best_il = static_cast<int>(i / t.n());
  d.then_planned = true;
  d.then_ahead = then.ahead;
  d.then_left = then.left;
}

// Replaces eq. 9's choice in `d` by the candidate of the highest information
// rate, when one gains at least min_gain over a scan where the robot stands;
// `between` holds each candidate's expected entropy over the components.
void ChooseByInformationRate(const MixtureScanEntropy& estimator,
                             const std::vector<std::size_t>& candidates,
                             const std::vector<float>& between, const NavParams& params,
                             NavDecision& d) {
  const TargetGrid& t = d.targets;
  estimator.EvaluateParts(0, 0, &d.stay_expected_entropy, nullptr);
  d.rate.assign(t.size(), std::nanf(""));
  std::vector<double> travel(candidates.size(), 0);
  tbb::parallel_for(std::size_t{0}, candidates.size(), [&](std::size_t c) {
    const std::size_t i = candidates[c];
    const double gain = d.stay_expected_entropy - between[i];
    if (!(gain >= params.rate.min_gain)) return;
    travel[c] = TravelSeconds(d, params, static_cast<int>(i % t.n()), static_cast<int>(i / t.n()));
    d.rate[i] = static_cast<float>(gain / (params.rate.overhead_s + travel[c]));
  });
  bool chosen = false;
  for (std::size_t c = 0; c < candidates.size(); ++c) {
    const std::size_t i = candidates[c];
    if (!std::isfinite(d.rate[i]) || (chosen && d.rate[i] <= d.best_rate)) continue;
    chosen = true;
    d.best_rate = d.rate[i];
    d.best_travel_s = travel[c];
    d.best_ia = static_cast<int>(i % t.n());
    d.best_il = static_cast<int>(i / t.n());
  }
  if (!chosen) return;
  d.chosen_by = TargetCriterion::kInformationRate;
  if (params.rate.horizon >= 2)
    ChoosePairByInformationRate(estimator, candidates, travel, params, d);
}

}  // namespace

std::string TargetCriterionName(TargetCriterion criterion) {
  return NameOf(criterion, kTargetCriterionNames);
}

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
  // The expected entropy over the components (which hypothesis), for the information rate.
  std::vector<float> between(t.size(), std::nanf(""));
  tbb::parallel_for(std::size_t{0}, candidates.size(), [&](std::size_t c) {
    const std::size_t i = candidates[c];
    const int ia = static_cast<int>(i % t.n()), il = static_cast<int>(i / t.n());
    double between_i = 0;
    d.expected_entropy[i] =
        static_cast<float>(estimator.EvaluateParts(t.Ahead(ia), t.Left(il), &between_i, nullptr));
    between[i] = static_cast<float>(between_i);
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
  if (d.found && params.criterion == TargetCriterion::kInformationRate) {
    ChooseByInformationRate(estimator, candidates, between, params, d);
  }
  if (d.found) {
    const std::size_t i = t.Index(d.best_ia, d.best_il);
    d.ahead = t.Ahead(d.best_ia);
    d.left = t.Left(d.best_il);
    d.best_expected_entropy = d.expected_entropy[i];
    d.best_cost = d.cost[i];
    d.best_objective = d.objective[i];
    d.path = HillClimbPath(d.cost, d.occupancy, t, params.cost, d.best_ia, d.best_il);
  }
  d.total_ms = total.Milliseconds();
  return d;
}

}  // namespace amloc
