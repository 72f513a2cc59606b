#include "engine/app/sensing_experiment.h"

#include <cmath>
#include <fstream>
#include <memory>
#include <vector>

#include "engine/entropy/beam_selector.h"
#include "engine/filter/markov_filter.h"
#include "engine/io/atomic_file.h"
#include "engine/io/directory.h"
#include "engine/io/plot.h"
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

// What a policy's belief looked like after each reading.
struct StepRecord {
  int sensor = -1;
  double entropy = 0;
  double l1_xy = 0;
  double l1_theta_deg = 0;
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

// Writes one policy's records as CSV.
Status WritePolicyCsv(const std::string& path, const std::vector<std::vector<StepRecord>>& runs) {
  std::string text = "run,step,sensor,entropy,l1_xy_m,l1_theta_deg\n";
  char row[160];
  for (std::size_t r = 0; r < runs.size(); ++r) {
    for (std::size_t i = 0; i < runs[r].size(); ++i) {
      const StepRecord& s = runs[r][i];
      std::snprintf(row, sizeof(row), "%zu,%zu,%d,%.6f,%.5f,%.4f\n", r + 1, i, s.sensor, s.entropy,
                    s.l1_xy, s.l1_theta_deg);
      text += row;
    }
  }
  return WriteTextFileAtomically(path, text);
}

// Returns the mean and standard deviation over runs of `field` at each step.
template <typename Field>
MeanCurve Aggregate(const std::vector<std::vector<StepRecord>>& runs, Field field) {
  MeanCurve series;
  const std::size_t steps = runs.front().size();
  for (std::size_t i = 0; i < steps; ++i) {
    double sum = 0, sum2 = 0;
    for (const auto& run : runs) {
      sum += field(run[i]);
      sum2 += field(run[i]) * field(run[i]);
    }
    const double n = static_cast<double>(runs.size());
    const double mean = sum / n;
    series.mean.push_back(mean);
    series.stddev.push_back(std::sqrt(std::max(0.0, sum2 / n - mean * mean)));
    series.count.push_back(static_cast<int>(runs.size()));
  }
  return series;
}

Status PlotBoth(const std::string& path, const std::string& title, const std::string& y_label,
                const MeanCurve& active, const MeanCurve& random) {
  std::vector<double> x(active.mean.size());
  for (std::size_t i = 0; i < x.size(); ++i) x[i] = static_cast<double>(i);
  PlotOptions options;
  options.title = title;
  options.x_label = "number of sonar readings";
  options.y_label = y_label;
  return WritePlotPng(
      path,
      {PlotSeries{"active (min expected entropy)", x, active.mean, active.stddev, {}},
       PlotSeries{"random", x, random.mean, random.stddev, {}}},
      options);
}

}  // namespace

Result<SensingExperimentResult> RunSensingExperiment(const SensingExperimentOptions& options,
                                                     const ExperimentProgress& progress) {
  if (options.runs <= 0 || options.steps <= 0) {
    return MakeError("", 0, options.runs <= 0 ? "runs" : "steps", "must be positive");
  }
  Status made = EnsureDirectory(options.out_dir, "out_dir");
  if (!made.ok()) return made.error();
  const SensorRig rig = MakeSonarRing(options.world.sonar);
  Result<World> world = BuildWorld(options.world, rig);
  if (!world.ok()) return world.error();
  const std::shared_ptr<const OccupancyMap>& map = world.value().map;
  const std::shared_ptr<const GridMap>& grid_map = world.value().grid_map;
  const std::shared_ptr<const SensorModel>& model = world.value().model;
  const RangeNoise noise = RangeNoise::Sonar();

  const SensingPolicy policies[] = {SensingPolicy::kEntropy, SensingPolicy::kRandom};
  std::vector<std::vector<StepRecord>> records[2];
  std::vector<int> all_sensors(rig.beams.size());
  for (std::size_t k = 0; k < all_sensors.size(); ++k) all_sensors[k] = static_cast<int>(k);
  std::string backend_name;
  for (int run = 1; run <= options.runs; ++run) {
    Result<std::vector<TrajectoryPoint>> trajectory = Wander(map, options, run);
    if (!trajectory.ok()) return trajectory.error();
    for (int p = 0; p < 2; ++p) {
      BackendChoice backend = CreateBackend(options.world.backend, model->tables, grid_map->free);
      backend_name = backend.name;
      MarkovFilter filter(grid_map, model, std::move(backend.backend), options.world.noise);
      BeamSelector selector(policies[p], options.method, options.seed + run);
      std::vector<StepRecord> steps;
      // Index 0: the uniform prior, before any reading.
      const Pose2 start = grid_map->WorldToGrid(trajectory.value().front().truth);
      const auto [xy0, theta0] = L1Errors(filter.belief(), start);
      steps.push_back(StepRecord{-1, filter.Entropy(), xy0, theta0});
      for (int i = 0; i < options.steps; ++i) {
        const TrajectoryPoint& point = trajectory.value()[i];
        if (i > 0) filter.Predict(IncrementBetween(trajectory.value()[i - 1].odom, point.odom));
        const int k = selector.Choose(filter, all_sensors);
        SimRandom reading_rng(ReadingSeed(options.seed, run, i, k));
        const BeamMount& beam = rig.beams[k];
        const double truth_range = TrueSonarRange(*map, Compose(point.truth, beam.mount),
                                                  beam.cone_width, rig.binning.max_range);
        filter.CorrectBeam(k, NoisyRange(truth_range, rig.binning.max_range, noise, reading_rng));
        const auto [xy, theta] = L1Errors(filter.belief(), grid_map->WorldToGrid(point.truth));
        steps.push_back(StepRecord{k, filter.Entropy(), xy, theta});
        if (progress) progress(run, SensingPolicyName(policies[p]), i + 1);
      }
      records[p].push_back(std::move(steps));
    }
  }

  SensingExperimentResult result;
  nlohmann::json& summary = result.summary;
  summary = {{"runs", options.runs},
             {"steps", options.steps},
             {"map", options.world.map_path},
             {"seed", options.seed},
             {"method", EntropyMethodName(options.method)},
             {"backend", backend_name},
             {"index", "number of readings; 0 is the uniform prior"},
             {"grid",
              {{"nx", grid_map->geometry.nx()},
               {"ny", grid_map->geometry.ny()},
               {"ntheta", grid_map->geometry.ntheta()},
               {"xy_res_m", grid_map->geometry.xy_res()}}}};
  MeanCurve entropy[2], xy[2], theta[2];
  for (int p = 0; p < 2; ++p) {
    const std::string name = SensingPolicyName(policies[p]);
    Status written = WritePolicyCsv(options.out_dir + "/" + name + ".csv", records[p]);
    if (!written.ok()) return written.error();
    entropy[p] = Aggregate(records[p], [](const StepRecord& s) { return s.entropy; });
    xy[p] = Aggregate(records[p], [](const StepRecord& s) { return s.l1_xy; });
    theta[p] = Aggregate(records[p], [](const StepRecord& s) { return s.l1_theta_deg; });
    summary[name] = {{"entropy_mean", entropy[p].mean}, {"entropy_std", entropy[p].stddev},
                     {"l1_xy_mean", xy[p].mean},        {"l1_xy_std", xy[p].stddev},
                     {"l1_theta_mean", theta[p].mean},  {"l1_theta_std", theta[p].stddev}};
    result.policies.push_back(SensingPolicyCurves{name, entropy[p], xy[p], theta[p]});
  }
  const std::string& dir = options.out_dir;
  for (const Status& s : {PlotBoth(dir + "/entropy.png", "Entropy of the belief", "entropy (nats)",
                                   entropy[0], entropy[1]),
                          PlotBoth(dir + "/error_xy.png", "Belief-weighted position error",
                                   "L1 error (m)", xy[0], xy[1]),
                          PlotBoth(dir + "/error_theta.png", "Belief-weighted heading error",
                                   "L1 error (deg)", theta[0], theta[1])}) {
    if (!s.ok()) return s.error();
  }
  Status written = WriteTextFileAtomically(dir + "/summary.json", summary.dump(2) + "\n");
  if (!written.ok()) return written.error();
  return result;
}

}  // namespace amloc
