// The world a run localizes in, built once by every command: map → grid →
// memory check → range tables and likelihoods → the filter on its backend.
#ifndef AMLOC_ENGINE_WORLD_WORLD_H_
#define AMLOC_ENGINE_WORLD_WORLD_H_

#include <cstdint>
#include <functional>
#include <memory>
#include <string>

#include "engine/common/enum_names.h"
#include "engine/common/status.h"
#include "engine/filter/markov_filter.h"
#include "engine/filter/motion_model.h"
#include "engine/log/log_reader.h"
#include "engine/map/grid_map.h"
#include "engine/registry/backend_registry.h"
#include "engine/sensor/beam_model.h"
#include "engine/sensor/sensor_rig.h"

namespace amloc {

// How the belief is held: the dense grid, the adaptive tiles (engine/adaptive), or
// dense when it fits the memory limit and adaptive otherwise.
enum class Representation { kDense, kAdaptive, kAuto };
inline constexpr EnumName<Representation> kRepresentationNames[] = {
    {Representation::kDense, "dense"},
    {Representation::kAdaptive, "adaptive"},
    {Representation::kAuto, "auto"}};

// What the world is made of: the map, the grid over it, the range sensor and its
// model, the motion noise, and where the filter computes.
struct WorldOptions {
  std::string map_path;
  double xy_res = 0.1;
  int angles = 360;
  SensorKind sensor = SensorKind::kLaser;
  SonarRingSpec sonar;
  LaserSpec laser;
  BeamModelParams beam_model;
  OdometryNoise noise;
  BackendRequest backend;
  std::uint64_t memory_limit_bytes = 0;  // 0 = half of physical memory
  Representation representation = Representation::kDense;
};

struct World {
  std::shared_ptr<const OccupancyMap> map;
  std::shared_ptr<const GridMap> grid_map;
  std::shared_ptr<const SensorModel> model;
  double model_seconds = 0;  // spent casting the range tables
};

// Told what the build is doing (printing is the caller's).
using WorldProgress = std::function<void(const std::string& message)>;
// Told of a backend warning: a request not met as asked, or a mid-run fallback.
using BackendWarning = std::function<void(const std::string& message)>;

// Returns the map at options.map_path.
Result<std::shared_ptr<const OccupancyMap>> LoadWorldMap(const WorldOptions& options);

// Returns the grid of options.xy_res × options.angles over `map` (up to
// kMaxSparseCells cells unless the representation is dense); errors name the map file.
Result<std::shared_ptr<const GridMap>> BuildWorldGrid(std::shared_ptr<const OccupancyMap> map,
                                                      const WorldOptions& options);

// Returns the bytes the filter needs for `rig` on `geometry` (belief, scratch, tables).
std::uint64_t WorldMemoryBytes(const GridGeometry& geometry, const SensorRig& rig);

// Returns the memory limit of `options` (its own, else half of physical memory).
std::uint64_t WorldMemoryLimit(const WorldOptions& options);

// Returns the world of `rig` on `grid_map` once it fits the memory limit (an
// error with code kRefusedMemory, before anything is allocated, when it does not).
Result<World> BuildWorld(std::shared_ptr<const GridMap> grid_map, const SensorRig& rig,
                         const WorldOptions& options, const WorldProgress& progress = {});

// Returns the world of `rig` over the map and grid of `options`.
Result<World> BuildWorld(const WorldOptions& options, const SensorRig& rig,
                         const WorldProgress& progress = {});

// Returns the rig that reads the first `options.sensor` scan of the log at `log_path`.
Result<SensorRig> RigOfLog(const WorldOptions& options, const std::string& log_path,
                           LogFormat format);

// Returns the rig `options` asks for without a log to read it from: the sonar ring;
// the laser of the first laser scan of `log_path` when given, else a 180-beam
// laser 1° apart from −90°.
Result<SensorRig> RigOfOptions(const WorldOptions& options, const std::string& log_path);

// Returns a filter in `world`, uniform over its free cells, computing on the
// backend options.backend asks for; `warn` (may be empty) hears its warnings.
std::unique_ptr<MarkovFilter> MakeFilter(const World& world, const WorldOptions& options,
                                         const BackendWarning& warn);

}  // namespace amloc

#endif  // AMLOC_ENGINE_WORLD_WORLD_H_
