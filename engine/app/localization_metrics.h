// How well a run tracked its reference poses: the first fix, convergence and
// the share of updates within tolerance.
#ifndef AMLOC_ENGINE_APP_LOCALIZATION_METRICS_H_
#define AMLOC_ENGINE_APP_LOCALIZATION_METRICS_H_

#include <optional>
#include <vector>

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

// Returns the metrics of a run's per-update errors (index 0 is update 1).
LocalizationMetrics ComputeMetrics(const std::vector<StepError>& errors,
                                   const Tolerance& tolerance);

}  // namespace amloc

#endif  // AMLOC_ENGINE_APP_LOCALIZATION_METRICS_H_
