#include "engine/app/navigation_experiment.h"

#include <sys/stat.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>

#include "engine/io/atomic_file.h"
#include "engine/control/clearance_map.h"
#include "engine/sim/controllers.h"
#include "engine/sim/sim_random.h"

namespace amloc {
namespace {

std::optional<double> Median(std::vector<double> values) {
  if (values.empty()) return std::nullopt;
  std::sort(values.begin(), values.end());
  const std::size_t n = values.size();
  return n % 2 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
}

nlohmann::json OrNull(const std::optional<double>& v) {
  return v ? nlohmann::json(*v) : nlohmann::json(nullptr);
}

// Returns a start pose in `region` (world) where the robot has `clearance`.
Result<Pose2> RandomStart(const ClearanceMap& map, const std::array<double, 4>& region,
                          double clearance, SimRandom& rng) {
  for (int i = 0; i < 100000; ++i) {
    const Pose2 p{rng.Uniform(region[0], region[2]), rng.Uniform(region[1], region[3]),
                  rng.Uniform(-kPi, kPi)};
    if (map.Fits(p.x, p.y, clearance)) return p;
  }
  return MakeError("", 0, "--start-region", "found no pose with room for the robot");
}

}  // namespace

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

Result<nlohmann::json> RunNavigationExperiment(const NavigationExperimentOptions& options,
                                               const NavigationExperimentProgress& progress) {
  if (options.runs <= 0) return MakeError("", 0, "--runs", "must be positive");
  if (::mkdir(options.out_dir.c_str(), 0755) != 0 && errno != EEXIST) {
    return MakeError(options.out_dir, 0, "--out",
                     std::string("cannot create: ") + std::strerror(errno));
  }
  Result<NavWorld> world = BuildNavWorld(options.base.model, options.base.nav);
  if (!world.ok()) return world.error();
  std::array<double, 4> region{};
  std::string region_source = "--start-region";
  if (options.start_region) {
    region = *options.start_region;
  } else if (auto corridor = CorridorOfMap(options.base.model.map_path)) {
    region = *corridor;
    region_source = "corridor of the rooms sidecar";
  } else {
    const OccupancyMap& m = *world.value().map;
    const Pose2 a = world.value().grid_map->GridToWorld({0, 0, 0});
    const Pose2 b =
        world.value().grid_map->GridToWorld({m.width * m.resolution, m.height * m.resolution, 0});
    region = {std::min(a.x, b.x), std::min(a.y, b.y), std::max(a.x, b.x), std::max(a.y, b.y)};
    region_source = "whole map";
  }
  if (!(region[2] > region[0] && region[3] > region[1])) {
    return MakeError("", 0, "--start-region", "needs x0 < x1 and y0 < y1");
  }
  const ClearanceMap clearance(world.value().map);
  const double robot_radius = RobotSpec{}.radius;

  std::string runs_csv =
      "run,policy,start_x,start_y,start_theta_deg,success,time_s,distance_m,scans,decisions,final_"
      "entropy,final_mass_near_truth\n";
  struct Tally {
    int runs = 0, success = 0;
    std::vector<double> times, distances;
  };
  std::vector<Tally> tally(options.policies.size());
  for (int run = 1; run <= options.runs; ++run) {
    SimRandom rng(options.seed * 1000003ull + static_cast<std::uint64_t>(run));
    Result<Pose2> start = RandomStart(clearance, region, robot_radius + 0.1, rng);
    if (!start.ok()) return start.error();
    for (std::size_t p = 0; p < options.policies.size(); ++p) {
      const NavPolicy policy = options.policies[p];
      NavigateOptions o = options.base;
      o.policy = policy;
      o.start = start.value();
      o.seed = options.seed * 7919ull + static_cast<std::uint64_t>(run);
      char stem[64];
      std::snprintf(stem, sizeof(stem), "/%s_%02d", NavPolicyName(policy).c_str(), run);
      const std::string base = options.out_dir + stem;
      o.belief_csv = base + "_belief.csv";
      o.path_csv = base + "_path.csv";
      o.decisions_csv = policy == NavPolicy::kActive ? base + "_decisions.csv" : "";
      o.summary_json = base + "_summary.json";
      o.figures_dir = options.figures ? base + "_figures" : "";
      Result<nlohmann::json> result = RunNavigate(o, world.value(), nullptr);
      if (!result.ok()) return result.error();
      const nlohmann::json& r = result.value();
      Tally& t = tally[p];
      ++t.runs;
      const bool ok = r["success"].get<bool>();
      if (ok) {
        ++t.success;
        t.times.push_back(r["time_s"].get<double>());
        t.distances.push_back(r["distance_m"].get<double>());
      }
      char row[400];
      std::snprintf(row, sizeof(row), "%d,%s,%.3f,%.3f,%.1f,%d,%s,%.2f,%d,%d,%.4f,%.4f\n", run,
                    NavPolicyName(policy).c_str(), start.value().x, start.value().y,
                    RadiansToDegrees(start.value().theta), ok ? 1 : 0,
                    ok ? std::to_string(r["time_s"].get<double>()).c_str() : "",
                    r["distance_m"].get<double>(), r["scans"].get<int>(), r["decisions"].get<int>(),
                    r["final"]["entropy"].get<double>(),
                    r["final"]["mass_near_truth"].get<double>());
      runs_csv += row;
      if (progress) progress(run, policy, r);
    }
  }
  nlohmann::json policies = nlohmann::json::object();
  for (std::size_t p = 0; p < options.policies.size(); ++p) {
    const Tally& t = tally[p];
    policies[NavPolicyName(options.policies[p])] = {
        {"runs", t.runs},
        {"success", t.success},
        {"success_rate", t.runs > 0 ? static_cast<double>(t.success) / t.runs : 0.0},
        {"time_s_median", OrNull(Median(t.times))},
        {"distance_m_median", OrNull(Median(t.distances))}};
  }
  const GridGeometry& g = world.value().grid_map->geometry;
  nlohmann::json summary = {
      {"map", options.base.model.map_path},
      {"runs", options.runs},
      {"seed", options.seed},
      {"budget_s", options.base.budget_s},
      {"start_region", region},
      {"start_region_source", region_source},
      {"success_rule",
       {{"mass", options.base.success_mass},
        {"xy_m", options.base.model.tolerance.xy_m},
        {"theta_deg", options.base.model.tolerance.theta_deg}}},
      {"medians", "over the successful runs; null when none succeeded"},
      {"grid", {{"nx", g.nx()}, {"ny", g.ny()}, {"ntheta", g.ntheta()}, {"xy_res", g.xy_res()}}},
      {"alpha", options.base.nav.alpha},
      {"policies", policies}};
  for (const auto& [path, text] :
       {std::pair<std::string, std::string>{options.out_dir + "/runs.csv", runs_csv},
        {options.out_dir + "/summary.json", summary.dump(2) + "\n"}}) {
    Status written = WriteTextFileAtomically(path, text);
    if (!written.ok()) return written.error();
  }
  return summary;
}

}  // namespace amloc
