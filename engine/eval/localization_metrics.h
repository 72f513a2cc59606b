// How well a run tracked its reference poses: the first fix, convergence and
// the share of updates within tolerance.
#ifndef AMLOC_ENGINE_EVAL_LOCALIZATION_METRICS_H_
#define AMLOC_ENGINE_EVAL_LOCALIZATION_METRICS_H_

#include <optional>
#include <vector>

#include "engine/common/pose.h"

namespace amloc {

// One sensor update's error against the truth (absent when the log has none).
struct StepError {
  std::optional<double> xy_m;
  std::optional<double> theta_deg;
};

struct Tolerance {
  double xy_m = 0.5;
  double theta_deg = 15.0;
};

struct LocalizationMetrics {
  std::optional<int> first_within_step;               // 1-based: first update within tolerance
  std::optional<int> converged_step;                  // first update after which all stay within
  std::optional<double> fraction_within_after_first;  // over updates with truth
  std::optional<double> median_error_xy_m;            // over updates from the first fix on
  int steps_with_truth = 0;
};

// Returns the error of the estimate `robot` (world) against `truth`; empty without truth.
StepError ErrorAgainst(const Pose2& robot, const std::optional<Pose2>& truth);

// Returns the metrics of a run's per-update errors (index 0 is update 1).
LocalizationMetrics ComputeMetrics(const std::vector<StepError>& errors,
                                   const Tolerance& tolerance);

// Without truth, whether the belief collapsed to one mode: the first update with
// at least `mass_threshold` inside the estimate's mode window, and how often after.
struct ModeCollapse {
  double mass_threshold = 0.9;
  std::optional<int> first_collapsed_step;               // 1-based
  std::optional<double> fraction_collapsed_after_first;  // updates from that one on
};

// Returns the collapse of a run's per-update mode masses (index 0 is update 1).
ModeCollapse ComputeModeCollapse(const std::vector<double>& mode_masses, double mass_threshold);

}  // namespace amloc

#endif  // AMLOC_ENGINE_EVAL_LOCALIZATION_METRICS_H_
