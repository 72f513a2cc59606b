// `amloc navigate`: one closed-loop active-navigation run against the in-process
// simulator. Each scan (every 0.5 simulated seconds) updates the Markov filter
// with the odometry since the last one and all 24 sonars; the policy moves the
// robot: `active` decides a target by eq. 9 (engine/nav) and follows the
// cost-optimal path with the dynamic window approach on the live sonar readings
// (engine/nav/dynamic_window.h; the simulator's safe-velocity filter is off, its
// collision check stays the ground truth); `wander` and `wall` are the
// simulator's passive controllers behind its safe-velocity filter.
// The run succeeds when ≥ success_mass of the belief lies within the tolerance
// (0.5 m, 15°) of the true pose.
#ifndef AMLOC_ENGINE_APP_NAVIGATE_RUN_H_
#define AMLOC_ENGINE_APP_NAVIGATE_RUN_H_

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>

#include "engine/app/nav_policy.h"
#include "engine/app/navigate_summary.h"
#include "engine/eval/localization_metrics.h"
#include "engine/filter/markov_filter.h"
#include "engine/io/figure.h"
#include "engine/nav/active_navigator.h"
#include "engine/nav/decision_validation.h"
#include "engine/nav/replan_rule.h"
#include "engine/nav/window_controller.h"
#include "engine/world/world.h"

namespace amloc {

// The active policy's local controller.
struct LocalControlOptions {
  WindowFollowerParams follower;  // its step_s is set to the simulator's step
  int scans_kept = 6;             // sonar scans whose readings are obstacles
  int points_per_reading = 5;     // obstacle points across each sonar's cone
};

struct NavigateOptions {
  WorldOptions world;   // map, grid, sonar ring, beam model, odometry noise, backend
  Tolerance tolerance;  // what counts as near the truth
  NavParams nav;
  LocalControlOptions local;
  NavPolicy policy = NavPolicy::kActive;
  std::optional<Pose2> start;  // true start pose (world); unset: random from the seed
  std::uint64_t seed = 1;      // simulator noise, wandering, and the random start
  double budget_s = 600;       // simulated seconds
  double success_mass = 0.9;   // share of the belief within the tolerance of the truth
  bool stop_on_success = true;
  ReplanParams replan;    // when the active policy decides again (engine/nav/replan_rule.h)
  int initial_scans = 2;  // scans taken standing before the first decision
  // With `validate`, every decision also runs the sampled full-grid E_a[H] beside
  // the mixture's (seed and threads are set per decision from the run's).
  bool validate = false;
  DecisionValidationParams validation;
  // Outputs; empty = not written.
  std::string path_csv;       // time, truth, odometry, estimate per scan
  std::string belief_csv;     // per scan: entropy, estimate, error, mass near the truth
  std::string decisions_csv;  // per decision: target, E_a[H], v(a), timings
  std::string summary_json;
  std::string figures_dir;  // pictures of the first `figure_decisions` decisions and the path
  int figure_decisions = 3;
  FigureFormat figure_format = FigureFormat::kPng;
};

// What every run over one map shares: the map, its grid, the sensor model, P_occ.
struct NavWorld {
  std::shared_ptr<const OccupancyMap> map;
  std::shared_ptr<const GridMap> grid_map;
  std::shared_ptr<const SensorModel> model;
  std::shared_ptr<const OccupancyField> field;
};

// Returns the world of `options` for the sonar ring (loads the map, checks the
// memory, casts the tables) with `nav`'s occupancy field.
Result<NavWorld> BuildNavWorld(const WorldOptions& options, const NavParams& nav);

// Progress: simulated time, entropy, mass near the truth.
using NavigateProgress = std::function<void(double time_s, double entropy, double mass_near)>;

// Checks that every output of `options` can be written and makes the figures
// folder (with its parents), before any work; errors name the option field.
Status PrepareNavigateOutputs(const NavigateOptions& options);

// Runs one closed loop in `world` and returns its summary (its JSON also written
// to options.summary_json); with options.validate the summary's `validation`
// compares each decision's E_a[H] with the sampled full-grid reference.
Result<NavigateSummary> RunNavigate(const NavigateOptions& options, const NavWorld& world,
                                    const NavigateProgress& progress);

}  // namespace amloc

#endif  // AMLOC_ENGINE_APP_NAVIGATE_RUN_H_
