#include "bench/bench_world.h"

#include <map>
#include <tuple>

#include "engine/backend/cpu_backend.h"
#include "engine/backend/reference_backend.h"
#include "engine/sensor/ray_cast.h"

namespace amloc::bench {
namespace {

// A room of nx × ny pixels at 0.1 m: a one-pixel wall around free space, with
// three boxes. Its grid (free bounding box plus one cell) is exactly nx × ny.
std::shared_ptr<OccupancyMap> MakeRoom(int nx, int ny) {
  auto map = std::make_shared<OccupancyMap>();
  map->width = nx;
  map->height = ny;
  map->resolution = 0.1;
  map->cells.assign(static_cast<std::size_t>(map->width) * map->height, CellState::kFree);
  for (int r = 0; r < map->height; ++r) {
    for (int c = 0; c < map->width; ++c) {
      const bool wall = r == 0 || c == 0 || r == map->height - 1 || c == map->width - 1;
      const bool box = (c > nx / 5 && c < nx / 5 + 6 && r > ny / 4 && r < ny / 4 + 8) ||
                       (c > nx / 2 && c < nx / 2 + 10 && r > 3 * ny / 4 && r < 3 * ny / 4 + 4) ||
                       (c > 4 * nx / 5 && c < 4 * nx / 5 + 3 && r > ny / 3 && r < ny / 2);
      if (wall || box)
        map->cells[static_cast<std::size_t>(r) * map->width + c] = CellState::kOccupied;
    }
  }
  return map;
}

}  // namespace

std::vector<BeamLikelihood> BenchWorld::ScanLikelihoods() const {
  std::vector<BeamLikelihood> beams;
  for (std::size_t k = 0; k < scan.size(); ++k) {
    beams.push_back(BeamLikelihood{model->tables->beam_table[k], model->tables->beam_offset[k],
                                   model->likelihood.LogRow(model->rig.binning.BinOf(scan[k]))});
  }
  return beams;
}

const BenchWorld& GetBenchWorld(int nx, int ny, int ntheta) {
  static std::map<std::tuple<int, int, int>, BenchWorld> cache;
  auto found = cache.find({nx, ny, ntheta});
  if (found != cache.end()) return found->second;
  BenchWorld world;
  std::shared_ptr<OccupancyMap> room = MakeRoom(nx, ny);
  // The grid is the room itself: one map pixel per cell.
  world.grid_map = std::make_shared<GridMap>(BuildGridMap(room, 0.1, ntheta).value());
  const SensorRig rig = MakeSonarRing(SonarRingSpec{});
  world.model =
      std::make_shared<SensorModel>(BuildSensorModel(*world.grid_map, rig, BeamModelParams{}));
  const Pose2 robot{0.1 * (nx / 2 + 0.5), 0.1 * (ny / 2 + 0.5), 0.3};
  for (const BeamMount& beam : rig.beams) {
    const Pose2 sensor = Compose(robot, beam.mount);
    world.scan.push_back(CastRay(*room, sensor.x, sensor.y, sensor.theta, rig.binning.max_range));
  }
  return cache.emplace(std::make_tuple(nx, ny, ntheta), std::move(world)).first->second;
}

std::unique_ptr<ComputeBackend> MakeBackend(const BenchWorld& world, bool reference) {
  std::unique_ptr<ComputeBackend> backend;
  if (reference) {
    backend = std::make_unique<ReferenceBackend>(world.model->tables, world.grid_map->free);
  } else {
    backend = std::make_unique<CpuBackend>(world.model->tables, world.grid_map->free, 0);
  }
  backend->SetBelief(UniformBelief(world.grid_map->geometry, world.grid_map->free.data()));
  return backend;
}

}  // namespace amloc::bench
