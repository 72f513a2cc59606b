#include "engine/app/entropy_run.h"

#include <cmath>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "engine/app/belief_model.h"
#include "engine/io/atomic_file.h"
#include "engine/io/belief_io.h"

namespace amloc {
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

Result<EntropyRunResult> RunEntropy(const EntropyOptions& options) {
  Result<LoadedBelief> loaded = LoadBelief(options.belief_path);
  if (!loaded.ok()) return loaded.error();
  const Belief& belief = loaded.value().belief;
  const GridGeometry& bg = belief.geometry();
  const std::string sidecar = BeliefSidecarPath(options.belief_path);
  if (options.grid_given && (!(std::fabs(options.world.xy_res - bg.xy_res()) <= 1e-9) ||
                             options.world.angles != bg.ntheta())) {
    char grid[96];
    std::snprintf(grid, sizeof(grid), "%.4g m x %d angles", bg.xy_res(), bg.ntheta());
    return MakeError(sidecar, 0, options.world.angles != bg.ntheta() ? "angles" : "xy_res",
                     std::string("the belief's grid is ") + grid +
                         "; leave {xy_res} and {angles} out to use it");
  }
  Result<std::optional<RecordedModel>> recorded =
      ReadRecordedModel(loaded.value().metadata.extra, sidecar);
  if (!recorded.ok()) return recorded.error();
  WorldOptions world_options = options.world;
  if (recorded.value()) {
    // What the user left open comes from the record; the rest is checked below.
    const RecordedModel& r = *recorded.value();
    if (options.from_belief.sensor) world_options.sensor = r.sensor;
    if (options.from_belief.beams) world_options.laser.beams = r.beams;
    if (options.from_belief.ranges) {
      world_options.laser.max_range = world_options.sonar.max_range = r.max_range_m;
      world_options.laser.bin_width = world_options.sonar.bin_width = r.bin_width_m;
    }
    if (options.from_belief.beam_model) world_options.beam_model = r.beam_model;
  }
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
  Result<SensorRig> rig = RigOfOptions(world_options, options.log_path);
  if (!rig.ok()) return rig.error();
  Result<World> world = BuildWorld(grid.value(), rig.value(), world_options);
  if (!world.ok()) return world.error();
  const SensorModel& model = *world.value().model;
  if (recorded.value()) {
    Status same = CheckSameModel(*recorded.value(), model, sidecar);
    if (!same.ok()) return same.error();
  }
  EntropyRunResult result;
  std::unique_ptr<MarkovFilter> filter =
      MakeFilter(world.value(), world_options,
                 [&result](const std::string& message) { result.warnings.push_back(message); });
  ComputeBackend& backend = filter->backend();
  backend.SetBelief(belief);
  if (backend.Normalize() <= 0) {
    return MakeError(options.belief_path, 0, "data", "belief holds no mass");
  }
  result.report = ComputeExpectedEntropies(backend, *grid.value(), model, options.request);
  result.sensor = SensorKindName(model.rig.kind);
  if (!options.json_path.empty()) {
    Status written =
        WriteTextFileAtomically(options.json_path, result.ToJson(options).dump(2) + "\n");
    if (!written.ok()) return written.error();
  }
  return result;
}

nlohmann::json EntropyRunResult::ToJson(const EntropyOptions& options) const {
  nlohmann::json json = EntropyReportJson(report);
  json["sensor"] = sensor;
  json["belief"] = options.belief_path;
  json["map"] = options.world.map_path;
  if (!warnings.empty()) {
    std::string joined;
    for (const std::string& w : warnings) joined += (joined.empty() ? "" : "; ") + w;
    json["warning"] = joined;
  }
  return json;
}

}  // namespace amloc
