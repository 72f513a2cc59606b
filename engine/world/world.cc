#include "engine/world/world.h"

#include <chrono>
#include <utility>

#include "engine/common/stopwatch.h"
#include "engine/log/scan_reader.h"
#include "engine/map/map_loader.h"
#include "engine/world/memory_budget.h"

namespace amloc {

Result<std::shared_ptr<const OccupancyMap>> LoadWorldMap(const WorldOptions& options) {
  Result<OccupancyMap> map = LoadMap(options.map_path);
  if (!map.ok()) return map.error();
  return std::shared_ptr<const OccupancyMap>(
      std::make_shared<OccupancyMap>(std::move(map).value()));
}

Result<std::shared_ptr<const GridMap>> BuildWorldGrid(std::shared_ptr<const OccupancyMap> map,
                                                      const WorldOptions& options) {
  const double max_cells =
      options.representation == Representation::kDense ? kMaxDenseCells : kMaxSparseCells;
  Result<GridMap> grid = BuildGridMap(std::move(map), options.xy_res, options.angles, max_cells);
  if (!grid.ok()) {
    Error error = grid.error();
    if (error.file.empty()) error.file = options.map_path;
    return error;
  }
  return std::shared_ptr<const GridMap>(std::make_shared<GridMap>(std::move(grid).value()));
}

std::uint64_t WorldMemoryBytes(const GridGeometry& geometry, const SensorRig& rig) {
  const RangeTableSet plan = PlanRangeTables(geometry, rig);
  return FilterMemoryBytes(geometry, static_cast<int>(plan.tables.size()),
                           BytesPerBin(plan.binning));
}

std::uint64_t WorldMemoryLimit(const WorldOptions& options) {
  return options.memory_limit_bytes > 0 ? options.memory_limit_bytes : DefaultMemoryLimit();
}

Result<World> BuildWorld(std::shared_ptr<const GridMap> grid_map, const SensorRig& rig,
                         const WorldOptions& options, const WorldProgress& progress) {
  const GridGeometry& g = grid_map->geometry;
  if (static_cast<double>(g.cells()) > kMaxDenseCells) {
    // Re-checked for the dense limit (a sparse grid may be larger).
    Result<GridGeometry> dense =
        GridGeometry::Create(g.origin_x(), g.origin_y(), g.xy_res(), g.nx(), g.ny(), g.ntheta());
    Error error = dense.error();
    error.file = options.map_path;
    return WithCode(error, ErrorCode::kRefusedMemory);
  }
  Status fits = CheckMemory(g, WorldMemoryBytes(g, rig), WorldMemoryLimit(options));
  if (!fits.ok()) return fits.error();
  if (progress) {
    progress("casting expected ranges for " + std::to_string(g.cells()) + " cells, " +
             std::to_string(PlanRangeTables(g, rig).tables.size()) + " table(s)");
  }
  World world;
  world.map = grid_map->map;
  const Stopwatch model_time;
  world.model =
      std::make_shared<const SensorModel>(BuildSensorModel(*grid_map, rig, options.beam_model));
  world.model_seconds = model_time.Seconds();
  world.grid_map = std::move(grid_map);
  return world;
}

Result<World> BuildWorld(const WorldOptions& options, const SensorRig& rig,
                         const WorldProgress& progress) {
  Result<std::shared_ptr<const OccupancyMap>> map = LoadWorldMap(options);
  if (!map.ok()) return map.error();
  Result<std::shared_ptr<const GridMap>> grid = BuildWorldGrid(map.value(), options);
  if (!grid.ok()) return grid.error();
  return BuildWorld(grid.value(), rig, options, progress);
}

Result<SensorRig> RigOfLog(const WorldOptions& options, const std::string& log_path,
                           LogFormat format) {
  Result<ScanEvent> scan = FirstScan(log_path, format, options.sensor);
  if (!scan.ok()) return scan.error();
  return RigForScan(scan.value(), options.sonar, options.laser);
}

Result<SensorRig> RigOfOptions(const WorldOptions& options, const std::string& log_path) {
  if (options.sensor == SensorKind::kSonar) return MakeSonarRing(options.sonar);
  if (!log_path.empty()) return RigOfLog(options, log_path, LogFormat::kAuto);
  LaserRecord laser;
  laser.start_angle = -kPi / 2;
  laser.angular_resolution = kPi / 180;
  laser.ranges.assign(180, 0.0);
  return LaserRigFromRecord(laser, options.laser);
}

std::unique_ptr<MarkovFilter> MakeFilter(const World& world, const WorldOptions& options,
                                         const BackendWarning& warn) {
  BackendRequest request = options.backend;
  request.warn = warn;
  BackendChoice backend = CreateBackend(request, world.model->tables, world.grid_map->free);
  if (!backend.warning.empty() && warn) warn(backend.warning);
  return std::make_unique<MarkovFilter>(world.grid_map, world.model, std::move(backend.backend),
                                        options.noise);
}

}  // namespace amloc
