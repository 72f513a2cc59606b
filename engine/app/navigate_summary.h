// What one navigation run reports (`amloc navigate --summary`, and each run of
// the navigation experiment).
#ifndef AMLOC_ENGINE_APP_NAVIGATE_SUMMARY_H_
#define AMLOC_ENGINE_APP_NAVIGATE_SUMMARY_H_

#include <cstdint>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "engine/app/nav_policy.h"
#include "engine/app/validation_tally.h"
#include "engine/common/pose.h"
#include "engine/eval/localization_metrics.h"
#include "engine/grid/grid_geometry.h"
#include "engine/nav/active_navigator.h"
#include "engine/sim/robot_simulator.h"

namespace amloc {

// The belief and the robot when the run ended.
struct NavigateFinal {
  double time_s = 0;
  double entropy = 0;
  double mass_near_truth = 0;
  Pose2 estimate;  // world
  Pose2 truth;     // world
  double error_xy_m = 0;
  double error_theta_deg = 0;
};

struct NavigateSummary {
  NavPolicy policy = NavPolicy::kActive;
  std::string map;
  std::uint64_t seed = 0;
  Pose2 start;  // world
  double budget_s = 0;
  bool success = false;
  double success_mass = 0;  // the success rule: this share of Bel within `tolerance`
  Tolerance tolerance;
  std::optional<double> time_s;  // to success
  double distance_m = 0;         // driven until success or the end
  int scans = 0;
  int decisions = 0;
  double entropy_first_scan = 0;
  int stuck_replans = 0;
  double decision_ms_mean = 0;
  double decision_ms_max = 0;
  NavigateFinal final_state;
  SimStats sim;
  GridGeometry grid;
  std::string backend;
  std::string representation;  // "dense" or "adaptive"
  std::vector<std::string> backend_warnings;
  std::optional<ValidationTally> validation;  // with NavigateOptions::validate
  NavParams decision;                         // how the active policies chose their targets

  // Returns the summary JSON: `policy`, `success`, `time_s` (null without
  // success), `distance_m`, `scans`, `decisions`, `decision_ms_mean`/`_max`,
  // `final`, `sim`, `grid`, `backend`, `validation` when validated, and `decision`
  // (DecisionJson).
  nlohmann::json ToJson() const;
};

// Returns the decision parameters the command line sets (eq. 9's weight, the
// targets, the mixture's E_a[H], the path cost, the information rate), so a
// summary says how its targets were chosen.
nlohmann::json DecisionJson(const NavParams& nav);

}  // namespace amloc

#endif  // AMLOC_ENGINE_APP_NAVIGATE_SUMMARY_H_
