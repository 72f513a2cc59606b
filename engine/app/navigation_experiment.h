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
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "engine/app/navigate_run.h"
#include "engine/app/navigation_assembly.h"
#include "engine/app/shard.h"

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
  bool figures = false;               // decision pictures and the path of every run
  std::optional<ShardRequest> shard;  // set: run this shard's runs only (shard.h)
};

struct NavigationExperimentSummary {
  std::string map;
  int runs = 0;
  std::uint64_t seed = 0;
  double budget_s = 0;
  std::array<double, 4> start_region{};  // world x0, y0, x1, y1
  std::string start_region_source;       // "given", "corridor of the rooms sidecar" or "whole map"
  double success_mass = 0;
  Tolerance tolerance;
  GridGeometry grid;
  NavParams decision;                           // of the active policies
  std::map<std::string, PolicyTally> policies;  // by NavPolicyName
  std::vector<PairedComparison> paired;         // every pair of policies, same starts

  // Returns summary.json: the settings, `policies` → name → {`runs`,
  // `success`, `success_rate`, `time_s_median`, `distance_m_median`} (null when
  // none succeeded) and `paired` (PairedJson).
  nlohmann::json ToJson() const;
};

// Progress: run (1-based), policy, that run's summary.
using NavigationExperimentProgress =
    std::function<void(int run, NavPolicy policy, const NavigateSummary& run_summary)>;

// Runs the experiment and writes into out_dir: per run a record (run_NN.json)
// and per policy `<policy>_NN_belief.csv`, `<policy>_NN_path.csv` and
// `_summary.json` (and `_decisions.csv` for active); then, unsharded, `runs.csv`
// (one row per run and policy) and summary.json, returning the summary; sharded,
// the shard's manifest, returning the settings without policies.
Result<NavigationExperimentSummary> RunNavigationExperiment(
    const NavigationExperimentOptions& options, const NavigationExperimentProgress& progress);

// Returns the `corridor: [x0, y0, x1, y1]` box of the rooms sidecar of the map
// at `map_path` (`<stem>.rooms.yaml`), or nullopt when there is none.
std::optional<std::array<double, 4>> CorridorOfMap(const std::string& map_path);

}  // namespace amloc

#endif  // AMLOC_ENGINE_APP_NAVIGATION_EXPERIMENT_H_
