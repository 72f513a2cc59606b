#include "engine/app/navigate_run.h"

#include <optional>
#include <utility>
#include <vector>

#include "engine/app/active_driver.h"
#include "engine/app/localize_filter.h"
#include "engine/app/navigate_figures.h"
#include "engine/app/navigate_records.h"
#include "engine/grid/belief_window.h"
#include "engine/io/atomic_file.h"
#include "engine/io/directory.h"
#include "engine/registry/backend_registry.h"
#include "engine/sim/controllers.h"
#include "engine/sim/random_pose.h"
#include "engine/sim/robot_simulator.h"

namespace amloc {
namespace {

// Returns the simulator of the run: the sonar ring of the model, the start
// pose given or drawn from the seed, and a passive policy's controller.
Result<std::unique_ptr<RobotSimulator>> CreateSimulator(const NavigateOptions& options,
                                                        const NavWorld& world) {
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
  return created;
}

// Writes the run's CSVs, path picture and summary JSON, those asked for.
Status WriteOutputs(const NavigateOptions& options, const GridMap& grid_map,
                    const NavigateRecords& records, const NavigateSummary& summary) {
  Status written = records.WriteCsvs(options.path_csv, options.belief_csv, options.decisions_csv);
  if (written.ok() && !options.figures_dir.empty()) {
    written = WritePathFigure(options.figures_dir, grid_map, records, options.success_mass,
                              options.figure_format);
  }
  if (written.ok() && !options.summary_json.empty()) {
    written = WriteTextFileAtomically(options.summary_json, summary.ToJson().dump(2) + "\n");
  }
  return written;
}

// The filter a navigation run updates: the dense grid on the world's tables, or
// the adaptive belief (whose decisions assemble the fine grid, so it must fit).
struct NavigateFilter {
  std::unique_ptr<MarkovFilter> dense;
  LocalizeFilter adaptive;
  BeliefFilter* filter = nullptr;
};

Result<NavigateFilter> MakeNavigateFilter(const NavigateOptions& options, const NavWorld& world,
                                          NavigateSummary& summary) {
  NavigateFilter made;
  const BackendWarning warn = [&summary](const std::string& message) {  // a Vulkan failure mid-run
    summary.backend_warnings.push_back(message);
  };
  if (options.world.representation == Representation::kAdaptive) {
    Result<LocalizeFilter> run =
        BuildLocalizeFilter(world.grid_map, world.model->rig, options.world, {}, warn);
    if (!run.ok()) return run.error();
    made.adaptive = std::move(run).value();
    Status fits = made.adaptive.adaptive->CheckDenseFits();
    if (!fits.ok()) {
      Error e = fits.error();
      e.message += "; navigate decides on it";
      return e;
    }
    summary.backend = made.adaptive.adaptive->Describe();
    made.filter = made.adaptive.filter;
    return made;
  }
  BackendRequest backend_request = options.world.backend;
  backend_request.warn = warn;
  BackendChoice backend = CreateBackend(backend_request, world.model->tables, world.grid_map->free);
  if (!backend.warning.empty()) summary.backend_warnings.push_back(backend.warning);
  summary.backend = backend.name;
  made.dense = std::make_unique<MarkovFilter>(world.grid_map, world.model,
                                              std::move(backend.backend), options.world.noise);
  made.filter = made.dense.get();
  return made;
}

}  // namespace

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

Status PrepareNavigateOutputs(const NavigateOptions& options) {
  Status writable = CheckAllWritable({{options.path_csv, "path_csv"},
                                      {options.belief_csv, "belief_csv"},
                                      {options.decisions_csv, "decisions_csv"},
                                      {options.summary_json, "summary_json"}});
  if (!writable.ok() || options.figures_dir.empty()) return writable;
  return EnsureDirectory(options.figures_dir, "figures_dir");
}

Result<NavigateSummary> RunNavigate(const NavigateOptions& options, const NavWorld& world,
                                    const NavigateProgress& progress) {
  Status outputs = PrepareNavigateOutputs(options);
  if (!outputs.ok()) return outputs.error();
  const GridMap& grid_map = *world.grid_map;
  Result<std::unique_ptr<RobotSimulator>> created = CreateSimulator(options, world);
  if (!created.ok()) return created.error();
  RobotSimulator& sim = *created.value();

  NavigateSummary summary;
  Result<NavigateFilter> made = MakeNavigateFilter(options, world, summary);
  if (!made.ok()) return made.error();
  NavigateFilter& navigate_filter = made.value();
  BeliefFilter& filter = *navigate_filter.filter;
  summary.representation = filter.Representation();

  std::optional<ActiveDriver> active;
  if (DecidesTargets(options.policy)) active.emplace(options, world, sim);
  NavigateRecords records;
  Pose2 last_odom = sim.odom();
  ScanRecord scan;
  scan.entropy = filter.Entropy();
  const double tolerance_theta = DegreesToRadians(options.tolerance.theta_deg);
  while (sim.time() < options.budget_s) {
    const SimStep step = sim.Step();
    if (!step.scan) continue;
    scan.scan += 1;
    scan.time_s = sim.time();
    filter.Predict(IncrementBetween(last_odom, sim.odom()));
    last_odom = sim.odom();
    if (active) active->AddScan(step.scan->ranges);
    filter.Correct(step.scan->ranges);
    scan.entropy = filter.Entropy();
    if (scan.scan == 1) summary.entropy_first_scan = scan.entropy;
    scan.estimate = filter.Estimate();
    scan.truth = sim.truth();
    scan.odom = sim.odom();
    scan.truth_grid = grid_map.WorldToGrid(sim.truth());
    scan.estimate_world = grid_map.GridToWorld(scan.estimate.pose);
    // Decisions and the success test read the belief on the fine grid.
    const Belief& belief = *filter.DenseBelief().value();
    scan.mass_near_truth =
        MassNearPose(belief, scan.truth_grid, options.tolerance.xy_m, tolerance_theta);
    records.AddScan(scan);
    if (progress) progress(scan.time_s, scan.entropy, scan.mass_near_truth);
    if (!summary.success && scan.mass_near_truth >= options.success_mass) {
      summary.success = true;
      summary.time_s = scan.time_s;
      summary.distance_m = sim.stats().distance_m;
      if (options.stop_on_success) break;
    }
    if (!active || scan.scan < options.initial_scans) continue;
    Status decided = active->AfterScan(scan.time_s, belief, scan.entropy, scan.truth_grid,
                                       scan.estimate.pose, records);
    if (!decided.ok()) return decided.error();
  }

  summary.policy = options.policy;
  summary.map = options.world.map_path;
  summary.seed = options.seed;
  summary.start = sim.config().start;
  summary.budget_s = options.budget_s;
  summary.success_mass = options.success_mass;
  summary.tolerance = options.tolerance;
  summary.decision = options.nav;
  if (!summary.success) summary.distance_m = sim.stats().distance_m;
  summary.scans = scan.scan;
  if (active) {
    summary.decisions = active->decisions();
    summary.stuck_replans = active->stuck_replans();
    summary.decision_ms_mean =
        active->decisions() > 0 ? active->decision_ms_sum() / active->decisions() : 0.0;
    summary.decision_ms_max = active->decision_ms_max();
  }
  const Pose2 truth_grid = grid_map.WorldToGrid(sim.truth());
  const Pose2& estimate = scan.estimate.pose;
  summary.final_state = {sim.time(),
                         scan.entropy,
                         scan.mass_near_truth,
                         grid_map.GridToWorld(estimate),
                         sim.truth(),
                         PositionDistance(estimate, truth_grid),
                         RadiansToDegrees(HeadingDistance(estimate, truth_grid))};
  summary.sim = sim.stats();
  summary.grid = grid_map.geometry;
  if (options.validate) {
    summary.validation = active ? active->validation() : ValidationTally{};
    summary.validation->samples_per_target = options.validation.samples;
  }
  Status written = WriteOutputs(options, grid_map, records, summary);
  if (!written.ok()) return written.error();
  return summary;
}

}  // namespace amloc
