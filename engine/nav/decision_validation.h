// Validating an active-navigation decision against the reference: the sampled
// full-grid E_a[H] (SampleScanEntropy, with its standard error) beside the
// mixture's for the chosen target and a few others, and whether the chosen
// target is also the best of them by the reference's E_a[H] + α·v(a).
#ifndef AMLOC_ENGINE_NAV_DECISION_VALIDATION_H_
#define AMLOC_ENGINE_NAV_DECISION_VALIDATION_H_

#include <cstdint>
#include <memory>
#include <vector>

#include "engine/nav/active_navigator.h"

namespace amloc {

struct DecisionValidationParams {
  int targets = 4;              // the chosen target and up to targets − 1 others
  double min_separation = 1.5;  // metres between compared targets (the others: best first)
  int samples = 16;             // draws of the sampled reference per target
  std::uint64_t seed = 1;
  int threads = 0;  // CPU threads of the reference (0 = all cores)
};

// One compared target.
struct ValidatedTarget {
  double ahead = 0, left = 0;
  double cost = 0;            // v(a)
  double mixture = 0;         // E_a[H] by the mixture method
  double sampled = 0;         // … by the sampled full-grid reference
  double standard_error = 0;  // of `sampled`
};

struct DecisionValidation {
  std::vector<ValidatedTarget> targets;     // the chosen target first
  double max_abs_deviation = 0;             // largest |mixture − sampled| over the targets
  double max_deviation_standard_error = 0;  // the reference's standard error there
  bool chosen_agrees = false;  // the chosen target minimises sampled + α·v among them
  int chosen_rank = 0;         // compared targets whose sampled + α·v is below the chosen one's
  double time_ms = 0;
};

// Returns the validation of `decision` (which must have found a target) made
// for `belief` on `grid_map` with `model` and the odometry `noise`.
DecisionValidation ValidateDecision(const NavDecision& decision, const Belief& belief,
                                    const GridMap& grid_map,
                                    std::shared_ptr<const SensorModel> model,
                                    const OdometryNoise& noise, double alpha,
                                    const DecisionValidationParams& params);

}  // namespace amloc

#endif  // AMLOC_ENGINE_NAV_DECISION_VALIDATION_H_
