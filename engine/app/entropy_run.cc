#include "engine/app/entropy_run.h"

#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "engine/io/atomic_file.h"
#include "engine/io/belief_io.h"
#include "engine/log/log_reader.h"
#include "engine/map/map_loader.h"

namespace amloc {
namespace {

// Returns the rig of `options`: sonar as configured, laser from the log's first
// scan or a 180-beam, 1°-spaced scan starting at −90°.
Result<SensorRig> EntropyRig(const EntropyOptions& options) {
  if (options.world.sensor == SensorKind::kSonar) return MakeSonarRing(options.world.sonar);
  if (!options.log_path.empty()) {
    return RigOfLog(options.world, options.log_path, LogFormat::kAuto);
  }
  LaserRecord laser;
  laser.start_angle = -kPi / 2;
  laser.angular_resolution = kPi / 180;
  laser.ranges.assign(180, 0.0);
  return LaserRigFromRecord(laser, options.world.laser);
}

}  // namespace

nlohmann::json EntropyReportJson(const EntropyReport& report) {
  nlohmann::json sensors = nlohmann::json::array();
  for (std::size_t i = 0; i < report.sensors.size(); ++i) {
    sensors.push_back(
        {{"index", report.sensors[i]}, {"expected_entropy", report.expected_entropy[i]}});
  }
  nlohmann::json json = {{"method", EntropyMethodName(report.method)},
                         {"prior_entropy", report.prior_entropy},
                         {"sensors", sensors},
                         {"best", report.best},
                         {"time_ms", report.time_ms},
                         {"backend", report.ran_on}};
  if (report.validation) {
    const EntropyValidation& v = *report.validation;
    json["validation"] = {{"reference", "exhaustive"},
                          {"exhaustive", v.exhaustive},
                          {"max_abs_deviation", v.max_abs_deviation},
                          {"max_rel_deviation", v.max_rel_deviation},
                          {"exhaustive_best", v.exhaustive_best},
                          {"best_agrees", v.best_agrees},
                          {"exhaustive_ms", v.exhaustive_ms}};
  }
  return json;
}

Result<nlohmann::json> RunEntropy(const EntropyOptions& options) {
  Result<LoadedBelief> loaded = LoadBelief(options.belief_path);
  if (!loaded.ok()) return loaded.error();
  const Belief& belief = loaded.value().belief;
  const GridGeometry& bg = belief.geometry();
  WorldOptions world_options = options.world;
  world_options.xy_res = bg.xy_res();
  world_options.angles = bg.ntheta();
  Result<std::shared_ptr<const OccupancyMap>> map = LoadWorldMap(world_options);
  if (!map.ok()) return map.error();
  Result<std::shared_ptr<const GridMap>> grid = BuildWorldGrid(map.value(), world_options);
  if (!grid.ok()) return grid.error();
  const GridGeometry& g = grid.value()->geometry;
  if (g.nx() != bg.nx() || g.ny() != bg.ny() || std::fabs(g.origin_x() - bg.origin_x()) > 1e-6 ||
      std::fabs(g.origin_y() - bg.origin_y()) > 1e-6) {
    return MakeError(options.belief_path, 0, "shape",
                     "belief grid " + std::to_string(bg.nx()) + " x " + std::to_string(bg.ny()) +
                         " does not match the map's grid " + std::to_string(g.nx()) + " x " +
                         std::to_string(g.ny()) + " at " + std::to_string(bg.xy_res()) + " m");
  }
  Result<SensorRig> rig = EntropyRig(options);
  if (!rig.ok()) return rig.error();
  Result<World> world = BuildWorld(grid.value(), rig.value(), world_options);
  if (!world.ok()) return world.error();
  const SensorModel& model = *world.value().model;
  std::vector<std::string> warnings;  // a Vulkan failure mid-computation
  std::unique_ptr<MarkovFilter> filter =
      MakeFilter(world.value(), world_options,
                 [&warnings](const std::string& message) { warnings.push_back(message); });
  ComputeBackend& backend = filter->backend();
  backend.SetBelief(belief);
  if (backend.Normalize() <= 0) {
    return MakeError(options.belief_path, 0, "data", "belief holds no mass");
  }
  const EntropyReport report =
      ComputeExpectedEntropies(backend, *grid.value(), model, options.request);
  nlohmann::json json = EntropyReportJson(report);
  json["sensor"] = SensorKindName(model.rig.kind);
  json["belief"] = options.belief_path;
  json["map"] = options.world.map_path;
  if (!warnings.empty()) {
    std::string joined;
    for (const std::string& w : warnings) joined += (joined.empty() ? "" : "; ") + w;
    json["warning"] = joined;
  }
  if (!options.json_path.empty()) {
    Status written = WriteTextFileAtomically(options.json_path, json.dump(2) + "\n");
    if (!written.ok()) return written.error();
  }
  return json;
}

}  // namespace amloc
