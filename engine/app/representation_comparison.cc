#include "engine/app/representation_comparison.h"

#include <algorithm>
#include <cmath>

#include "engine/app/localize_filter.h"
#include "engine/common/stopwatch.h"
#include "engine/log/scan_reader.h"

namespace amloc {
namespace {

// Returns ½ Σ |a − b| over the cells of two beliefs of one geometry, in double.
double TotalVariation(const Belief& a, const Belief& b) {
  const GridGeometry& g = a.geometry();
  double sum = 0;
  for (std::size_t i = 0; i < g.padded_size(); ++i) {
    sum += std::fabs(static_cast<double>(a.data()[i]) - b.data()[i]);
  }
  return sum / 2;
}

// One representation's filter over the log, timed, with its errors against the truth.
struct Side {
  LocalizeFilter run;
  double seconds = 0;
  std::vector<StepError> errors;
  PoseEstimate estimate;

  void Step(const ScanEvent& scan, const Pose2& previous_odom, bool first, double recovery) {
    const Stopwatch time;
    BeliefFilter& filter = *run.filter;
    if (!first) filter.Predict(IncrementBetween(previous_odom, scan.odom));
    if (!first && recovery > 0) filter.MixUniform(recovery);
    filter.Correct(ReadingsInRigOrder(run.world.model->rig, scan));
    estimate = filter.Estimate();
    seconds += time.Seconds();
    // The filter tracks the sensor's frame; the truth is the robot's.
    const Pose2 robot =
        Compose(run.world.grid_map->GridToWorld(estimate.pose), Inverse(scan.sensor_mount));
    errors.push_back(ErrorAgainst(robot, scan.truth));
  }
};

}  // namespace

Result<RepresentationComparison> CompareRepresentations(const LocalizeOptions& options,
                                                        const std::vector<int>& tv_steps) {
  WorldOptions world = options.world;
  world.representation = Representation::kAdaptive;  // a grid the dense side may refuse
  Result<std::shared_ptr<const OccupancyMap>> map = LoadWorldMap(world);
  if (!map.ok()) return map.error();
  Result<std::shared_ptr<const GridMap>> grid_map = BuildWorldGrid(map.value(), world);
  if (!grid_map.ok()) return grid_map.error();
  Result<ScanReader> opened = OpenLogInput(options.input, world.sensor);
  if (!opened.ok()) return opened.error();
  ScanReader& reader = opened.value();

  RepresentationComparison comparison;
  Side dense, adaptive;
  Pose2 previous_odom;
  int step = 0;
  while (options.input.max_steps <= 0 || step < options.input.max_steps) {
    Result<std::optional<ScanEvent>> scan = reader.Next();
    if (!scan.ok()) continue;  // malformed lines are skipped, as localize does
    if (!scan.value()) break;
    const ScanEvent& event = *scan.value();
    if (step == 0) {
      Result<SensorRig> rig = RigForScan(event, world.sonar, world.laser);
      if (!rig.ok()) return rig.error();
      for (auto [side, kind] : {std::make_pair(&dense, Representation::kDense),
                                std::make_pair(&adaptive, Representation::kAdaptive)}) {
        world.representation = kind;
        Result<LocalizeFilter> run =
            BuildLocalizeFilter(grid_map.value(), rig.value(), world, {}, {});
        if (!run.ok()) return run.error();
        side->run = std::move(run).value();
      }
      comparison.level = adaptive.run.level;
    }
    ++step;
    dense.Step(event, previous_odom, step == 1, options.recovery);
    adaptive.Step(event, previous_odom, step == 1, options.recovery);
    previous_odom = event.odom;
    RepresentationStep row;
    row.step = step;
    row.estimate_distance_m = std::hypot(dense.estimate.pose.x - adaptive.estimate.pose.x,
                                         dense.estimate.pose.y - adaptive.estimate.pose.y);
    row.heading_difference_deg = RadiansToDegrees(
        std::fabs(WrapAngle(dense.estimate.pose.theta - adaptive.estimate.pose.theta)));
    row.tiled = adaptive.run.adaptive->tiled();
    if (std::find(tv_steps.begin(), tv_steps.end(), step) != tv_steps.end()) {
      row.total_variation = TotalVariation(*dense.run.filter->DenseBelief().value(),
                                           *adaptive.run.filter->DenseBelief().value());
    }
    comparison.steps.push_back(row);
  }
  if (step == 0)
    return NoScansError(options.input.source(), world.sensor, reader.ignored_other_kind());
  RepresentationStep& last = comparison.steps.back();
  if (!last.total_variation) {
    last.total_variation = TotalVariation(*dense.run.filter->DenseBelief().value(),
                                          *adaptive.run.filter->DenseBelief().value());
  }
  comparison.dense = ComputeMetrics(dense.errors, options.tolerance);
  comparison.adaptive = ComputeMetrics(adaptive.errors, options.tolerance);
  comparison.dense_seconds = dense.seconds;
  comparison.adaptive_seconds = adaptive.seconds;
  comparison.handoffs = adaptive.run.adaptive->handoffs();
  comparison.respreads = adaptive.run.adaptive->respreads();
  comparison.peak_tiles = adaptive.run.adaptive->peak_tiles();
  return comparison;
}

}  // namespace amloc
