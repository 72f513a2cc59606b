// `amloc experiment active-navigation`: the paper's §4.1. Each run draws a true
// start pose (uniform in the start region, random heading, room for the robot)
// and runs every policy (`active`, `wander`, `wall`) from it with the same seed,
// each from a uniform belief, until success (≥ 0.9 of the belief within 0.5 m and
// 15° of the truth) or the budget.
#ifndef AMLOC_ENGINE_APP_NAVIGATION_EXPERIMENT_H_
#define AMLOC_ENGINE_APP_NAVIGATION_EXPERIMENT_H_

#include <array>
#include <cstdint>
#include <functional>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "engine/app/navigate_run.h"

namespace amloc {

struct NavigationExperimentOptions {
  NavigateOptions base;  // model, navigation parameters, budget, success rule
  int runs = 10;
  // World x0, y0, x1, y1 of the start region; unset: the `corridor` box of the
  // map's `<stem>.rooms.yaml` sidecar when there is one, else the whole map.
  std::optional<std::array<double, 4>> start_region;
  std::uint64_t seed = 1;
  std::vector<NavPolicy> policies{NavPolicy::kActive, NavPolicy::kWander, NavPolicy::kWall};
  std::string out_dir;
  bool figures = false;  // decision pictures and the path of every run
};

// Progress: run (1-based), policy, that run's summary.
using NavigationExperimentProgress =
    std::function<void(int run, NavPolicy policy, const nlohmann::json& run_summary)>;

// Runs the experiment and writes into out_dir: per run and policy
// `<policy>_NN_belief.csv` and `<policy>_NN_path.csv` (and `_decisions.csv` for
// active), `runs.csv` (one row per run and policy) and summary.json: `policies` →
// {active, wander, wall} → {`runs`, `success`, `success_rate`, `time_s_median`,
// `distance_m_median`} (medians over the successful runs; null when none), plus
// the settings. Returns the summary.
Result<nlohmann::json> RunNavigationExperiment(const NavigationExperimentOptions& options,
                                               const NavigationExperimentProgress& progress);

// Returns the `corridor: [x0, y0, x1, y1]` box of the rooms sidecar of the map
// at `map_path` (`<stem>.rooms.yaml`), or nullopt when there is none.
std::optional<std::array<double, 4>> CorridorOfMap(const std::string& map_path);

}  // namespace amloc

#endif  // AMLOC_ENGINE_APP_NAVIGATION_EXPERIMENT_H_
