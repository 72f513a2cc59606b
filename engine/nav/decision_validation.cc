#include "engine/nav/decision_validation.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "engine/common/stopwatch.h"

namespace amloc {

DecisionValidation ValidateDecision(const NavDecision& decision, const Belief& belief,
                                    const GridMap& grid_map,
                                    std::shared_ptr<const SensorModel> model,
                                    const OdometryNoise& noise, double alpha,
                                    const DecisionValidationParams& params) {
  const Stopwatch stopwatch;
  const TargetGrid& t = decision.targets;
  // Candidates by objective, best first; the chosen one leads (it is the best).
  std::vector<std::size_t> order;
  for (std::size_t i = 0; i < decision.objective.size(); ++i) {
    if (std::isfinite(decision.objective[i])) order.push_back(i);
  }
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return decision.objective[a] < decision.objective[b];
  });
  std::vector<std::size_t> picked{t.Index(decision.best_ia, decision.best_il)};
  const auto point = [&](std::size_t i) {
    return Pose2{t.Ahead(static_cast<int>(i % t.n())), t.Left(static_cast<int>(i / t.n())), 0};
  };
  for (std::size_t i : order) {
    if (static_cast<int>(picked.size()) >= params.targets) break;
    const bool far = std::all_of(picked.begin(), picked.end(), [&](std::size_t j) {
      return PositionDistance(point(i), point(j)) >= params.min_separation;
    });
    if (far) picked.push_back(i);
  }
  DecisionValidation v;
  double chosen_objective = 0;
  std::vector<double> others;  // the other targets' sampled + α·v
  for (std::size_t k = 0; k < picked.size(); ++k) {
    const std::size_t i = picked[k];
    ValidatedTarget target;
    target.ahead = point(i).x;
    target.left = point(i).y;
    target.cost = decision.cost[i];
    target.mixture = decision.expected_entropy[i];
    const SampledScanEntropy sampled =
        SampleScanEntropy(belief, grid_map, model, noise, target.ahead, target.left, params.samples,
                          params.seed + k, params.threads);
    target.sampled = sampled.mean;
    target.standard_error = sampled.standard_error;
    const double deviation = std::fabs(target.mixture - target.sampled);
    if (k == 0 || deviation > v.max_abs_deviation) {
      v.max_abs_deviation = deviation;
      v.max_deviation_standard_error = target.standard_error;
    }
    const double objective = target.sampled + alpha * target.cost;
    if (k == 0) {
      chosen_objective = objective;
    } else {
      others.push_back(objective);
    }
    v.targets.push_back(target);
  }
  v.chosen_rank = static_cast<int>(
      std::count_if(others.begin(), others.end(), [&](double o) { return o < chosen_objective; }));
  v.chosen_agrees = v.chosen_rank == 0;
  v.time_ms = stopwatch.Milliseconds();
  return v;
}

}  // namespace amloc
