#include "engine/app/navigate_run.h"

#include <sys/stat.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <cstring>
#include <vector>

#include "engine/io/atomic_file.h"
#include "engine/io/belief_picture.h"
#include "engine/map/map_loader.h"
#include "engine/nav/nav_pictures.h"
#include "engine/nav/window_controller.h"
#include "engine/sim/carmen_lines.h"
#include "engine/sim/controllers.h"
#include "engine/sim/robot_simulator.h"
#include "engine/sim/simulate_run.h"

namespace amloc {
namespace {

Status EnsureDir(const std::string& dir, const std::string& field) {
  if (dir.empty() || ::mkdir(dir.c_str(), 0755) == 0 || errno == EEXIST) return {};
  return MakeError(dir, 0, field, std::string("cannot create: ") + std::strerror(errno));
}

std::string Fmt(const char* format, ...) __attribute__((format(printf, 1, 2)));
std::string Fmt(const char* format, ...) {
  char buffer[512];
  va_list args;
  va_start(args, format);
  std::vsnprintf(buffer, sizeof(buffer), format, args);
  va_end(args);
  return buffer;
}

nlohmann::json PoseJson(const Pose2& p) {
  return {{"x", p.x}, {"y", p.y}, {"theta_deg", RadiansToDegrees(p.theta)}};
}

// Writes the five pictures of one decision.
Status WriteDecisionFigures(const std::string& dir, int index, const NavDecision& d,
                            const Belief& belief, const GridMap& grid_map, const Pose2& truth_grid,
                            const Pose2& estimate) {
  const std::string stem = dir + Fmt("/decision_%02d_", index);
  BeliefPictureOptions picture;
  picture.truth = truth_grid;
  picture.estimate = estimate;
  Result<RgbImage> bel = RenderBeliefPicture(belief, grid_map, picture);
  if (!bel.ok()) return bel.error();
  for (const Status& s :
       {WritePng(stem + "belief.png", bel.value()),
        WritePng(stem + "pocc.png", RenderTargetField(d, d.occupancy, false)),
        WritePng(stem + "cost.png", RenderTargetField(d, d.cost, true)),
        WritePng(stem + "entropy.png", RenderTargetField(d, d.expected_entropy, false)),
        WritePng(stem + "objective.png", RenderTargetField(d, d.objective, true))}) {
    if (!s.ok()) return s;
  }
  return {};
}

// Returns `p` (odometry frame) relative to the robot at odometry pose `odom`.
Pose2 RelativeTo(const Pose2& odom, const Pose2& p) {
  const double c = std::cos(odom.theta), s = std::sin(odom.theta);
  const double dx = p.x - odom.x, dy = p.y - odom.y;
  return {c * dx + s * dy, -s * dx + c * dy, 0};
}

}  // namespace

std::string NavPolicyName(NavPolicy policy) {
  switch (policy) {
    case NavPolicy::kActive:
      return "active";
    case NavPolicy::kWander:
      return "wander";
    case NavPolicy::kWall:
      return "wall";
  }
  return "?";
}

Result<NavPolicy> ParseNavPolicy(const std::string& name, const std::string& field) {
  if (name == "active") return NavPolicy::kActive;
  if (name == "wander") return NavPolicy::kWander;
  if (name == "wall") return NavPolicy::kWall;
  return MakeError("", 0, field, "expected active, wander or wall, got '" + name + "'");
}

double MassNearPose(const Belief& belief, const Pose2& truth, const Tolerance& tolerance) {
  const GridGeometry& g = belief.geometry();
  const int ct = g.BinOf(truth.theta);
  const int rt =
      static_cast<int>(std::floor(DegreesToRadians(tolerance.theta_deg) / g.theta_res()));
  const int x0 = std::max(
      0, static_cast<int>(std::floor((truth.x - tolerance.xy_m - g.origin_x()) / g.xy_res())));
  const int x1 = std::min(
      g.nx() - 1,
      static_cast<int>(std::floor((truth.x + tolerance.xy_m - g.origin_x()) / g.xy_res())));
  const int y0 = std::max(
      0, static_cast<int>(std::floor((truth.y - tolerance.xy_m - g.origin_y()) / g.xy_res())));
  const int y1 = std::min(
      g.ny() - 1,
      static_cast<int>(std::floor((truth.y + tolerance.xy_m - g.origin_y()) / g.xy_res())));
  const double max_theta = DegreesToRadians(tolerance.theta_deg);
  double mass = 0;
  for (int dt = -std::min(rt, g.ntheta() / 2); dt <= std::min(rt, (g.ntheta() - 1) / 2); ++dt) {
    const int it = ((ct + dt) % g.ntheta() + g.ntheta()) % g.ntheta();
    if (std::fabs(WrapAngle(g.BinTheta(it) - truth.theta)) > max_theta) continue;
    for (int iy = y0; iy <= y1; ++iy) {
      const float* row = belief.Row(it, iy);
      const double dy = g.CellCenterY(iy) - truth.y;
      for (int ix = x0; ix <= x1; ++ix) {
        if (std::hypot(g.CellCenterX(ix) - truth.x, dy) <= tolerance.xy_m) mass += row[ix];
      }
    }
  }
  return mass;
}

Result<NavWorld> BuildNavWorld(const WorldOptions& options, const NavParams& nav) {
  Result<World> built = BuildWorld(options, MakeSonarRing(options.sonar));
  if (!built.ok()) return built.error();
  NavWorld world;
  world.map = built.value().map;
  world.grid_map = built.value().grid_map;
  world.model = built.value().model;
  world.field = std::make_shared<const OccupancyField>(*world.grid_map, nav.field);
  return world;
}

Result<nlohmann::json> RunNavigate(const NavigateOptions& options, const NavWorld& world,
                                   const NavigateProgress& progress) {
  Status made = EnsureDir(options.figures_dir, "--figures");
  if (!made.ok()) return made.error();
  const GridMap& grid_map = *world.grid_map;
  SimConfig config;
  config.sonar = options.world.sonar;
  config.seed = options.seed;
  if (options.start) {
    config.start = *options.start;
  } else {
    const ClearanceMap clearance(world.map);
    SimRandom pick(options.seed ^ 0x5DEECE66Dull);
    Result<Pose2> start = RandomFreePose(clearance, config.robot.radius + 0.1, pick);
    if (!start.ok()) return start.error();
    config.start = start.value();
  }
  Result<std::unique_ptr<RobotSimulator>> created = RobotSimulator::Create(world.map, config);
  if (!created.ok()) {
    Error e = created.error();
    if (e.file.empty()) e.file = options.world.map_path;
    return e;
  }
  RobotSimulator& sim = *created.value();
  if (options.policy == NavPolicy::kWander) sim.SetController(MakeWanderController(options.seed));
  if (options.policy == NavPolicy::kWall) sim.SetController(MakeWallFollowController());

  std::vector<std::string> backend_warnings;  // a Vulkan failure mid-run
  BackendRequest backend_request = options.world.backend;
  backend_request.warn = [&backend_warnings](const std::string& message) {
    backend_warnings.push_back(message);
  };
  BackendChoice backend = CreateBackend(backend_request, world.model->tables, grid_map.free);
  if (!backend.warning.empty()) backend_warnings.push_back(backend.warning);
  const std::string backend_name = backend.name;
  MarkovFilter filter(world.grid_map, world.model, std::move(backend.backend), options.world.noise);

  std::string path_csv =
      "time_s,true_x,true_y,true_theta_deg,odom_x,odom_y,odom_theta_deg,est_x,est_y,est_theta_"
      "deg\n";
  std::string belief_csv =
      "scan,time_s,entropy,est_x,est_y,est_theta_deg,error_xy_m,error_theta_deg,mass_near_truth,"
      "mode_mass\n";
  std::string decisions_csv =
      "decision,time_s,reason,ahead_m,left_m,expected_entropy,cost,objective,prior_entropy,entropy_"
      "now,"
      "components,evaluated,fit_ms,occupancy_ms,cost_ms,entropy_ms,total_ms\n";
  std::vector<PathPoint> truth_path, estimate_path, decision_marks;

  // The dynamic window's view of the surroundings: the live sonar readings.
  auto obstacles = std::make_shared<SonarObstacleMemory>(
      sim.sonar_rig(), options.world.sonar.max_range, options.local.scans_kept,
      options.local.points_per_reading);
  WindowFollowerParams follower = options.local.follower;
  follower.window.step_s = config.step_s;

  Pose2 last_odom = sim.odom();
  std::vector<std::string> lines;
  int scans = 0, decisions = 0;
  bool success = false;
  double success_time = 0, success_distance = 0;
  double decision_ms_sum = 0, decision_ms_max = 0;
  double entropy = filter.Entropy(), mass_near = 0, entropy_first_scan = 0;
  PoseEstimate estimate{};
  // Active state.
  bool planned = false;
  double plan_time = 0, plan_entropy = 0;
  // Validation against the sampled reference.
  nlohmann::json validated = nlohmann::json::array();
  double validation_max = 0, validation_max_se = 0, validation_ms = 0, validation_bias = 0;
  int validation_agrees = 0, validation_targets = 0;
  Pose2 progress_pose = sim.odom();
  double progress_time = 0;
  int stuck_replans = 0;
  std::vector<Pose2> path_waypoints;  // of the path being followed (odometry frame)
  struct StalledTarget {
    Pose2 odom;  // the target, odometry frame
    double time_s = 0;
  };
  std::vector<StalledTarget> stalled;

  while (sim.time() < options.budget_s) {
    lines.clear();
    sim.Step(lines);
    const std::string* sonar = nullptr;
    for (const std::string& line : lines) {
      if (line.rfind("SONAR ", 0) == 0) sonar = &line;
    }
    if (sonar == nullptr) continue;
    ++scans;
    const double now = sim.time();
    filter.Predict(IncrementBetween(last_odom, sim.odom()));
    last_odom = sim.odom();
    const std::vector<double> ranges = SonarLineRanges(*sonar);
    obstacles->AddScan(ranges, sim.odom());
    filter.Correct(ranges);
    entropy = filter.Entropy();
    if (scans == 1) entropy_first_scan = entropy;
    estimate = filter.Estimate();
    const Pose2 truth_grid = grid_map.WorldToGrid(sim.truth());
    mass_near = MassNearPose(filter.belief(), truth_grid, options.tolerance);
    const Pose2 est_world = grid_map.GridToWorld(estimate.pose);
    const Pose2& t = sim.truth();
    const Pose2& o = sim.odom();
    path_csv += Fmt("%.2f,%.4f,%.4f,%.2f,%.4f,%.4f,%.2f,%.4f,%.4f,%.2f\n", now, t.x, t.y,
                    RadiansToDegrees(t.theta), o.x, o.y, RadiansToDegrees(o.theta), est_world.x,
                    est_world.y, RadiansToDegrees(est_world.theta));
    belief_csv += Fmt("%d,%.2f,%.5f,%.4f,%.4f,%.2f,%.4f,%.2f,%.5f,%.5f\n", scans, now, entropy,
                      est_world.x, est_world.y, RadiansToDegrees(est_world.theta),
                      PositionDistance(estimate.pose, truth_grid),
                      RadiansToDegrees(HeadingDistance(estimate.pose, truth_grid)), mass_near,
                      estimate.mode_mass);
    truth_path.push_back({truth_grid.x, truth_grid.y});
    estimate_path.push_back({estimate.pose.x, estimate.pose.y});
    if (progress) progress(now, entropy, mass_near);
    if (!success && mass_near >= options.success_mass) {
      success = true;
      success_time = now;
      success_distance = sim.stats().distance_m;
      if (options.stop_on_success) break;
    }
    if (options.policy != NavPolicy::kActive || scans < options.initial_scans) continue;

    // Re-plan?
    const char* reason = nullptr;
    if (!planned) {
      reason = "first";
    } else if (sim.controller_finished()) {
      reason = "reached";
    } else if (entropy < plan_entropy - options.replan_entropy_drop) {
      reason = "belief";
    } else if (now - plan_time >= options.replan_period_s) {
      reason = "period";
    }
    if (PositionDistance(sim.odom(), progress_pose) > 0.15) {
      progress_pose = sim.odom();
      progress_time = now;
    } else if (reason == nullptr && now - progress_time >= options.stuck_time_s) {
      reason = "stuck";
    }
    if (reason == nullptr) continue;
    // Decisions avoid recently stalled targets: the belief, and so the plan, has
    // barely changed, and the same target would lead back into the same corner.
    if (std::string(reason) == "stuck" && !path_waypoints.empty()) {
      stalled.push_back({path_waypoints.back(), now});
    }
    std::vector<NavStall> stalls;
    for (const StalledTarget& s : stalled) {
      if (now - s.time_s > options.stall_memory_s) continue;
      const Pose2 target = RelativeTo(sim.odom(), s.odom);
      stalls.push_back({target.x, target.y});
    }
    const NavDecision d = DecideTarget(filter.belief(), grid_map, *world.field, *world.model,
                                       options.world.noise, options.nav, stalls);
    ++decisions;
    decision_ms_sum += d.total_ms;
    decision_ms_max = std::max(decision_ms_max, d.total_ms);
    planned = true;
    plan_time = now;
    plan_entropy = entropy;
    progress_pose = sim.odom();
    progress_time = now;
    if (std::string(reason) == "stuck") ++stuck_replans;
    decision_marks.push_back({truth_grid.x, truth_grid.y});
    decisions_csv +=
        Fmt("%d,%.2f,%s,%.2f,%.2f,%.4f,%.4f,%.4f,%.4f,%.4f,%zu,%d,%.2f,%.2f,%.2f,%.2f,%.2f\n",
            decisions, now, reason, d.ahead, d.left, d.best_expected_entropy, d.best_cost,
            d.best_objective, d.prior_entropy, entropy, d.mixture.size(), d.evaluated, d.fit_ms,
            d.occupancy_ms, d.cost_ms, d.entropy_ms, d.total_ms);
    if (options.validate && d.found) {
      DecisionValidationParams params = options.validation;
      params.seed = options.seed * 1000003ull + static_cast<std::uint64_t>(decisions);
      params.threads = options.world.backend.threads;
      const DecisionValidation v = ValidateDecision(d, filter.belief(), grid_map, world.model,
                                                    options.world.noise, options.nav.alpha, params);
      if (validated.empty() || v.max_abs_deviation > validation_max) {
        validation_max = v.max_abs_deviation;
        validation_max_se = v.max_deviation_standard_error;
      }
      validation_agrees += v.chosen_agrees ? 1 : 0;
      validation_targets += static_cast<int>(v.targets.size());
      validation_ms += v.time_ms;
      nlohmann::json targets = nlohmann::json::array();
      for (const ValidatedTarget& t : v.targets) {
        validation_bias += t.mixture - t.sampled;
        targets.push_back({{"ahead_m", t.ahead},
                           {"left_m", t.left},
                           {"cost", t.cost},
                           {"mixture", t.mixture},
                           {"sampled", t.sampled},
                           {"standard_error", t.standard_error}});
      }
      validated.push_back({{"decision", decisions},
                           {"time_s", now},
                           {"max_abs_deviation", v.max_abs_deviation},
                           {"max_deviation_standard_error", v.max_deviation_standard_error},
                           {"chosen_agrees", v.chosen_agrees},
                           {"targets", targets}});
    }
    if (!options.figures_dir.empty() && decisions <= options.figure_decisions) {
      Status written = WriteDecisionFigures(options.figures_dir, decisions, d, filter.belief(),
                                            grid_map, truth_grid, estimate.pose);
      if (!written.ok()) return written.error();
    }
    if (!d.found || d.path.empty()) {
      // Nowhere worth going: wander until the next re-plan.
      path_waypoints.clear();
      sim.SetVelocityFilter(true);
      sim.SetController(MakeWanderController(options.seed + static_cast<std::uint64_t>(decisions)));
      continue;
    }
    std::vector<Pose2> waypoints;
    for (std::size_t i = 1; i < d.path.size(); ++i) {
      const Pose2 local{d.targets.Ahead(d.path[i].ia), d.targets.Left(d.path[i].il), 0};
      waypoints.push_back(Compose(sim.odom(), local));
    }
    path_waypoints = waypoints;
    sim.SetVelocityFilter(false);
    sim.SetController(MakeWindowPathController(std::move(waypoints), obstacles, follower));
  }

  const Pose2 truth_grid = grid_map.WorldToGrid(sim.truth());
  nlohmann::json summary = {
      {"policy", NavPolicyName(options.policy)},
      {"map", options.world.map_path},
      {"seed", options.seed},
      {"start", PoseJson(config.start)},
      {"budget_s", options.budget_s},
      {"success", success},
      {"success_rule",
       {{"mass", options.success_mass},
        {"xy_m", options.tolerance.xy_m},
        {"theta_deg", options.tolerance.theta_deg}}},
      {"time_s", success ? nlohmann::json(success_time) : nlohmann::json(nullptr)},
      {"distance_m", success ? success_distance : sim.stats().distance_m},
      {"scans", scans},
      {"decisions", decisions},
      {"entropy_first_scan", entropy_first_scan},
      {"stuck_replans", stuck_replans},
      {"decision_ms_mean", decisions > 0 ? decision_ms_sum / decisions : 0.0},
      {"decision_ms_max", decision_ms_max},
      {"final",
       {{"time_s", sim.time()},
        {"entropy", entropy},
        {"mass_near_truth", mass_near},
        {"estimate", PoseJson(grid_map.GridToWorld(estimate.pose))},
        {"truth", PoseJson(sim.truth())},
        {"error_xy_m", PositionDistance(estimate.pose, truth_grid)},
        {"error_theta_deg", RadiansToDegrees(HeadingDistance(estimate.pose, truth_grid))}}},
      {"sim",
       {{"distance_m", sim.stats().distance_m},
        {"emergency_stops", sim.stats().emergency_stops},
        {"min_clearance_m", sim.stats().min_clearance_m}}},
      {"grid",
       {{"nx", grid_map.geometry.nx()},
        {"ny", grid_map.geometry.ny()},
        {"ntheta", grid_map.geometry.ntheta()},
        {"xy_res", grid_map.geometry.xy_res()}}},
      {"backend", backend_name},
  };
  if (!backend_warnings.empty()) summary["backend_warnings"] = backend_warnings;
  if (options.validate) {
    const int n = static_cast<int>(validated.size());
    summary["validation"] = {
        {"decisions", n},
        {"targets_compared", validation_targets},
        {"samples_per_target", options.validation.samples},
        {"max_abs_deviation", validation_max},
        {"max_deviation_standard_error", validation_max_se},
        {"mean_deviation", validation_targets > 0
                               ? nlohmann::json(validation_bias / validation_targets)
                               : nlohmann::json(nullptr)},
        {"chosen_agrees", validation_agrees},
        {"agreement_rate", n > 0 ? nlohmann::json(static_cast<double>(validation_agrees) / n)
                                 : nlohmann::json(nullptr)},
        {"time_ms", validation_ms},
        {"per_decision", validated}};
  }
  const std::pair<const std::string*, const std::string*> outputs[] = {
      {&options.path_csv, &path_csv},
      {&options.belief_csv, &belief_csv},
      {&options.decisions_csv, &decisions_csv}};
  for (const auto& [path, text] : outputs) {
    if (path->empty()) continue;
    Status written = WriteTextFileAtomically(*path, *text);
    if (!written.ok()) return written.error();
  }
  if (!options.figures_dir.empty()) {
    Status written = WritePng(options.figures_dir + "/path.png",
                              RenderPathOnMap(grid_map, truth_path, estimate_path, decision_marks));
    if (!written.ok()) return written.error();
  }
  if (!options.summary_json.empty()) {
    Status written = WriteTextFileAtomically(options.summary_json, summary.dump(2) + "\n");
    if (!written.ok()) return written.error();
  }
  return summary;
}

}  // namespace amloc
