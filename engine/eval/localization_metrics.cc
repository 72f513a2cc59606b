#include "engine/eval/localization_metrics.h"

#include <algorithm>

namespace amloc {

LocalizationMetrics ComputeMetrics(const std::vector<StepError>& errors,
                                   const Tolerance& tolerance) {
  LocalizationMetrics m;
  const auto within = [&](const StepError& e) {
    return e.xy_m && e.theta_deg && *e.xy_m <= tolerance.xy_m &&
           *e.theta_deg <= tolerance.theta_deg;
  };
  for (std::size_t i = 0; i < errors.size(); ++i) {
    if (errors[i].xy_m) ++m.steps_with_truth;
    if (!m.first_within_step && within(errors[i])) m.first_within_step = static_cast<int>(i) + 1;
  }
  if (!m.first_within_step) return m;
  int counted = 0, inside = 0;
  std::vector<double> after;
  for (std::size_t i = *m.first_within_step - 1; i < errors.size(); ++i) {
    if (!errors[i].xy_m) continue;
    ++counted;
    inside += within(errors[i]);
    after.push_back(*errors[i].xy_m);
  }
  m.fraction_within_after_first = counted > 0 ? static_cast<double>(inside) / counted : 0.0;
  std::sort(after.begin(), after.end());
  if (!after.empty()) {
    const std::size_t h = after.size() / 2;
    m.median_error_xy_m = after.size() % 2 ? after[h] : 0.5 * (after[h - 1] + after[h]);
  }
  // Converged: the last run of in-tolerance updates reaches the end of the log.
  for (std::size_t i = errors.size(); i-- > 0;) {
    if (!errors[i].xy_m) continue;
    if (!within(errors[i])) break;
    m.converged_step = static_cast<int>(i) + 1;
  }
  return m;
}

ModeCollapse ComputeModeCollapse(const std::vector<double>& mode_masses, double mass_threshold) {
  ModeCollapse collapse;
  collapse.mass_threshold = mass_threshold;
  int collapsed_after = 0;
  for (std::size_t i = 0; i < mode_masses.size(); ++i) {
    const bool one_mode = mode_masses[i] >= mass_threshold;
    if (!collapse.first_collapsed_step && one_mode) {
      collapse.first_collapsed_step = static_cast<int>(i) + 1;
    }
    if (collapse.first_collapsed_step) collapsed_after += one_mode;
  }
  if (collapse.first_collapsed_step) {
    collapse.fraction_collapsed_after_first =
        static_cast<double>(collapsed_after) /
        (static_cast<int>(mode_masses.size()) - *collapse.first_collapsed_step + 1);
  }
  return collapse;
}

StepError ErrorAgainst(const Pose2& robot, const std::optional<Pose2>& truth) {
  StepError error;
  if (truth) {
    error.xy_m = PositionDistance(robot, *truth);
    error.theta_deg = RadiansToDegrees(HeadingDistance(robot, *truth));
  }
  return error;
}

}  // namespace amloc
