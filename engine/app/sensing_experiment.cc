#include "engine/app/sensing_experiment.h"

#include <cmath>
#include <memory>
#include <vector>

#include "engine/app/shard_recorder.h"
#include "engine/entropy/beam_selector.h"
#include "engine/filter/markov_filter.h"
#include "engine/io/directory.h"
#include "engine/sim/controllers.h"
#include "engine/sim/random_pose.h"
#include "engine/sim/range_sim.h"
#include "engine/sim/robot_simulator.h"

namespace amloc {
namespace {

struct TrajectoryPoint {
  Pose2 truth;  // world
  Pose2 odom;
};

// Returns Σ Bel(l)·‖(x, y)_l − truth‖ and Σ Bel(l)·|θ_l − θ_true| (degrees), truth in
// the grid frame.
std::pair<double, double> L1Errors(const Belief& belief, const Pose2& truth) {
  const GridGeometry& g = belief.geometry();
  double xy = 0, theta = 0;
  for (int it = 0; it < g.ntheta(); ++it) {
    const double dtheta = RadiansToDegrees(std::fabs(WrapAngle(g.BinTheta(it) - truth.theta)));
    for (int iy = 0; iy < g.ny(); ++iy) {
      const float* row = belief.Row(it, iy);
      const double dy = g.CellCenterY(iy) - truth.y;
      for (int ix = 0; ix < g.nx(); ++ix) {
        if (row[ix] == 0) continue;
        xy += row[ix] * std::hypot(g.CellCenterX(ix) - truth.x, dy);
        theta += row[ix] * dtheta;
      }
    }
  }
  return {xy, theta};
}

// Returns a seed mixing the run, step and sensor, so both policies see the same
// noise whenever they read the same sonar at the same step (SplitMix64 finaliser).
std::uint64_t ReadingSeed(std::uint64_t seed, int run, int step, int sensor) {
  std::uint64_t z = seed ^ (static_cast<std::uint64_t>(run) << 40) ^
                    (static_cast<std::uint64_t>(step) << 16) ^ static_cast<std::uint64_t>(sensor);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
  return z ^ (z >> 31);
}

// Returns the robot's poses, one per reading, as it wanders from a random start.
Result<std::vector<TrajectoryPoint>> Wander(std::shared_ptr<const OccupancyMap> map,
                                            const SensingExperimentOptions& options, int run) {
  SimConfig config;
  config.sonar = options.world.sonar;
  config.seed = options.seed * 1000003ull + run;
  SimRandom rng(config.seed);
  const ClearanceMap clearance(map);
  Result<Pose2> start = RandomFreePose(clearance, config.robot.radius + 0.1, rng);
  if (!start.ok()) return start.error();
  config.start = start.value();
  Result<std::unique_ptr<RobotSimulator>> sim = RobotSimulator::Create(map, config);
  if (!sim.ok()) return sim.error();
  sim.value()->SetController(MakeWanderController(config.seed));
  std::vector<TrajectoryPoint> trajectory;
  std::vector<std::string> lines;
  const int steps_per_reading =
      std::max(1, static_cast<int>(std::lround(options.step_period_s / config.step_s)));
  for (int i = 0; i < options.steps; ++i) {
    trajectory.push_back({sim.value()->truth(), sim.value()->odom()});
    for (int k = 0; k < steps_per_reading; ++k) {
      lines.clear();
      sim.value()->Step(lines);
    }
  }
  return trajectory;
}

}  // namespace

Result<SensingExperimentResult> RunSensingExperiment(const SensingExperimentOptions& options,
                                                     const ExperimentProgress& progress) {
  if (options.runs <= 0 || options.steps <= 0) {
    return MakeError("", 0, options.runs <= 0 ? "runs" : "steps", "must be positive");
  }
  Status made = EnsureDirectory(options.out_dir, "out_dir");
  if (!made.ok()) return made.error();
  Result<ShardRecorder> shard = ShardRecorder::Begin(
      options.shard, options.out_dir, options.world.map_path, options.seed, options.runs, "{runs}");
  if (!shard.ok()) return shard.error();
  const SensorRig rig = MakeSonarRing(options.world.sonar);
  Result<World> world = BuildWorld(options.world, rig);
  if (!world.ok()) return world.error();
  const std::shared_ptr<const OccupancyMap>& map = world.value().map;
  const std::shared_ptr<const GridMap>& grid_map = world.value().grid_map;
  const std::shared_ptr<const SensorModel>& model = world.value().model;
  const RangeNoise noise = RangeNoise::Sonar();

  const SensingPolicy policies[] = {SensingPolicy::kEntropy, SensingPolicy::kRandom};
  std::vector<int> all_sensors(rig.beams.size());
  for (std::size_t k = 0; k < all_sensors.size(); ++k) all_sensors[k] = static_cast<int>(k);
  std::string backend_name;
  for (int run : shard.value().runs()) {
    Result<std::vector<TrajectoryPoint>> trajectory = Wander(map, options, run);
    if (!trajectory.ok()) return trajectory.error();
    SensingRunRecord record;
    record.run = run;
    for (int p = 0; p < 2; ++p) {
      BackendChoice backend = CreateBackend(options.world.backend, model->tables, grid_map->free);
      backend_name = backend.name;
      MarkovFilter filter(grid_map, model, std::move(backend.backend), options.world.noise);
      BeamSelector selector(policies[p], options.method, options.seed + run);
      selector.Validate(options.validate);
      std::vector<SensingStep>& steps = record.policies[p];
      // Index 0: the uniform prior, before any reading.
      const Pose2 start = grid_map->WorldToGrid(trajectory.value().front().truth);
      const auto [xy0, theta0] = L1Errors(filter.belief(), start);
      steps.push_back(SensingStep{-1, filter.Entropy(), xy0, theta0});
      for (int i = 0; i < options.steps; ++i) {
        const TrajectoryPoint& point = trajectory.value()[i];
        if (i > 0) filter.Predict(IncrementBetween(trajectory.value()[i - 1].odom, point.odom));
        const int k = selector.Choose(filter, all_sensors);
        if (const auto& ranked = selector.last_report(); ranked && ranked->validation) {
          record.validation.deviation_nats.push_back(ranked->validation->max_abs_deviation);
          record.validation.fell_back.push_back(!ranked->fallback.empty());
        }
        SimRandom reading_rng(ReadingSeed(options.seed, run, i, k));
        const BeamMount& beam = rig.beams[k];
        const double truth_range = TrueSonarRange(*map, Compose(point.truth, beam.mount),
                                                  beam.cone_width, rig.binning.max_range);
        filter.CorrectBeam(k, NoisyRange(truth_range, rig.binning.max_range, noise, reading_rng));
        const auto [xy, theta] = L1Errors(filter.belief(), grid_map->WorldToGrid(point.truth));
        steps.push_back(SensingStep{k, filter.Entropy(), xy, theta});
        if (progress) progress(run, SensingPolicyName(policies[p]), i + 1);
      }
    }
    Status written = WriteSensingRecord(options.out_dir, record);
    if (!written.ok()) return written.error();
    shard.value().AddFile(RunRecordName(run));
  }

  const nlohmann::json settings = {{"runs", options.runs},
                                   {"steps", options.steps},
                                   {"map", options.world.map_path},
                                   {"seed", options.seed},
                                   {"method", EntropyMethodName(options.method)},
                                   {"validate", options.validate},
                                   {"backend", backend_name},
                                   {"index", "number of readings; 0 is the uniform prior"},
                                   {"grid",
                                    {{"nx", grid_map->geometry.nx()},
                                     {"ny", grid_map->geometry.ny()},
                                     {"ntheta", grid_map->geometry.ntheta()},
                                     {"xy_res_m", grid_map->geometry.xy_res()}}}};
  if (!shard.value().sharded()) {
    return AssembleSensingExperiment(options.out_dir, options.runs, settings,
                                     options.figure_format);
  }
  Status finished = shard.value().Finish(settings);
  if (!finished.ok()) return finished.error();
  SensingExperimentResult result;
  result.summary = settings;
  return result;
}

}  // namespace amloc
