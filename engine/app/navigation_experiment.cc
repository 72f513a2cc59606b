#include "engine/app/navigation_experiment.h"

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <string>

#include "engine/app/shard_recorder.h"
#include "engine/control/clearance_map.h"
#include "engine/io/directory.h"
#include "engine/sim/sim_random.h"

namespace amloc {
namespace {

// Returns a start pose in `region` (world) where the robot has `clearance`.
Result<Pose2> RandomStart(const ClearanceMap& map, const std::array<double, 4>& region,
                          double clearance, SimRandom& rng) {
  for (int i = 0; i < 100000; ++i) {
    const Pose2 p{rng.Uniform(region[0], region[2]), rng.Uniform(region[1], region[3]),
                  rng.Uniform(-kPi, kPi)};
    if (map.Fits(p.x, p.y, clearance)) return p;
  }
  return MakeError("", 0, "start_region", "found no pose with room for the robot");
}

}  // namespace

nlohmann::json NavigationExperimentSummary::ToJson() const {
  return {{"map", map},
          {"runs", runs},
          {"seed", seed},
          {"budget_s", budget_s},
          {"start_region", start_region},
          {"start_region_source", start_region_source},
          {"success_rule",
           {{"mass", success_mass}, {"xy_m", tolerance.xy_m}, {"theta_deg", tolerance.theta_deg}}},
          {"medians", "over the successful runs; null when none succeeded"},
          {"grid",
           {{"nx", grid.nx()},
            {"ny", grid.ny()},
            {"ntheta", grid.ntheta()},
            {"xy_res_m", grid.xy_res()}}},
          {"decision", DecisionJson(decision)},
          {"policies", PoliciesJson(policies)},
          {"paired", PairedJson(paired)}};
}

std::optional<std::array<double, 4>> CorridorOfMap(const std::string& map_path) {
  const std::size_t dot = map_path.rfind('.');
  if (dot == std::string::npos) return std::nullopt;
  std::ifstream in(map_path.substr(0, dot) + ".rooms.yaml");
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("corridor:", 0) != 0) continue;
    std::array<double, 4> box{};
    if (std::sscanf(line.c_str(), "corridor: [%lf, %lf, %lf, %lf]", &box[0], &box[1], &box[2],
                    &box[3]) == 4) {
      return box;
    }
  }
  return std::nullopt;
}

Result<NavigationExperimentSummary> RunNavigationExperiment(
    const NavigationExperimentOptions& options, const NavigationExperimentProgress& progress) {
  if (options.runs <= 0) return MakeError("", 0, "runs", "must be positive");
  Status made = EnsureDirectory(options.out_dir, "out_dir");
  if (!made.ok()) return made.error();
  Result<NavWorld> world = BuildNavWorld(options.base.world, options.base.nav);
  if (!world.ok()) return world.error();
  NavigationExperimentSummary summary;
  std::array<double, 4>& region = summary.start_region;
  summary.start_region_source = "given";
  if (options.start_region) {
    region = *options.start_region;
  } else if (auto corridor = CorridorOfMap(options.base.world.map_path)) {
    region = *corridor;
    summary.start_region_source = "corridor of the rooms sidecar";
  } else {
    const OccupancyMap& m = *world.value().map;
    const Pose2 a = world.value().grid_map->GridToWorld({0, 0, 0});
    const Pose2 b =
        world.value().grid_map->GridToWorld({m.width * m.resolution, m.height * m.resolution, 0});
    region = {std::min(a.x, b.x), std::min(a.y, b.y), std::max(a.x, b.x), std::max(a.y, b.y)};
    summary.start_region_source = "whole map";
  }
  if (!(region[2] > region[0] && region[3] > region[1])) {
    return MakeError("", 0, "start_region", "needs x0 < x1 and y0 < y1");
  }
  const ClearanceMap clearance(world.value().map);
  const double robot_radius = RobotSpec{}.radius;

  summary.map = options.base.world.map_path;
  summary.runs = options.runs;
  summary.seed = options.seed;
  summary.budget_s = options.base.budget_s;
  summary.success_mass = options.base.success_mass;
  summary.tolerance = options.base.tolerance;
  summary.grid = world.value().grid_map->geometry;
  summary.decision = options.base.nav;
  const nlohmann::json settings = summary.ToJson();
  Result<ShardRecorder> shard = ShardRecorder::Begin(options.shard, options.out_dir, summary.map,
                                                     summary.seed, options.runs, "{runs}");
  if (!shard.ok()) return shard.error();
  for (int run : shard.value().runs()) {
    SimRandom rng(options.seed * 1000003ull + static_cast<std::uint64_t>(run));
    Result<Pose2> start = RandomStart(clearance, region, robot_radius + 0.1, rng);
    if (!start.ok()) return start.error();
    NavRunRecord record;
    record.run = run;
    for (const NavPolicy policy : options.policies) {
      NavigateOptions o = options.base;
      o.policy = policy;
      o.start = start.value();
      o.seed = options.seed * 7919ull + static_cast<std::uint64_t>(run);
      char stem[64];
      std::snprintf(stem, sizeof(stem), "%s_%02d", NavPolicyName(policy).c_str(), run);
      const std::string base = options.out_dir + "/" + stem;
      o.belief_csv = base + "_belief.csv";
      o.path_csv = base + "_path.csv";
      o.decisions_csv = DecidesTargets(policy) ? base + "_decisions.csv" : "";
      o.summary_json = base + "_summary.json";
      o.figures_dir = options.figures ? base + "_figures" : "";
      Result<NavigateSummary> result = RunNavigate(o, world.value(), nullptr);
      if (!result.ok()) return result.error();
      const NavigateSummary& r = result.value();
      record.rows.push_back(NavRunRow{
          NavPolicyName(policy), start.value(), r.success ? r.time_s : std::nullopt, r.distance_m,
          r.scans, r.decisions, r.final_state.entropy, r.final_state.mass_near_truth});
      for (const std::string* path :
           {&o.belief_csv, &o.path_csv, &o.summary_json, &o.decisions_csv, &o.figures_dir}) {
        if (!path->empty()) shard.value().AddFile(path->substr(options.out_dir.size() + 1));
      }
      if (progress) progress(run, policy, r);
    }
    Status written = WriteNavRecord(options.out_dir, record);
    if (!written.ok()) return written.error();
    shard.value().AddFile(RunRecordName(run));
  }
  if (shard.value().sharded()) {
    Status finished = shard.value().Finish(settings);
    if (!finished.ok()) return finished.error();
    return summary;
  }
  Result<NavigationTallies> tallies =
      AssembleNavigationExperiment(options.out_dir, options.runs, settings);
  if (!tallies.ok()) return tallies.error();
  summary.policies = std::move(tallies.value().policies);
  summary.paired = std::move(tallies.value().paired);
  return summary;
}

}  // namespace amloc
