// A map resampled to the position grid's own resolution: which (x, y) cells can
// hold the robot, plus the source map for ray casting.
#ifndef AMLOC_ENGINE_MAP_GRID_MAP_H_
#define AMLOC_ENGINE_MAP_GRID_MAP_H_

#include <cstddef>
#include <cstdint>
#include <memory>

#include "engine/common/aligned_buffer.h"
#include "engine/common/pose.h"
#include "engine/common/status.h"
#include "engine/grid/grid_geometry.h"
#include "engine/map/occupancy_map.h"

namespace amloc {

// The grid lives in the map frame (x, y of the map's pixel (0, 0) lower-left
// corner at 0, 0); `map_to_world` places that frame in the world (the map's
// origin [x, y, yaw]).
struct GridMap {
  GridGeometry geometry;
  // free[iy · row_stride + ix] is 1 when every map pixel inside cell (ix, iy) is
  // free, 0 when any is occupied or unknown (unknown counts as occupied).
  AlignedBuffer<std::uint8_t> free;
  std::size_t free_cells = 0;  // number of free (x, y) cells
  std::shared_ptr<const OccupancyMap> map;
  Pose2 map_to_world;

  // Returns whether (x, y) cell (ix, iy) is free; out of range is not free.
  bool IsFree(int ix, int iy) const {
    if (ix < 0 || iy < 0 || ix >= geometry.nx() || iy >= geometry.ny()) return false;
    return free[static_cast<std::size_t>(iy) * geometry.row_stride() + ix] != 0;
  }
  // Returns a world pose expressed in the grid's (map) frame.
  Pose2 WorldToGrid(const Pose2& world) const;
  // Returns a grid-frame pose expressed in the world.
  Pose2 GridToWorld(const Pose2& grid) const;
};

// Returns `map` resampled to cells of `xy_res` metres and `ntheta` angle bins. The
// grid covers the bounding box of the map's free pixels plus one cell on each
// side; a cell is free only when every map pixel it overlaps is free. Errors: a
// map with no free pixel, a non-positive resolution, a grid of more than
// `max_cells` cells (x, y and θ).
Result<GridMap> BuildGridMap(std::shared_ptr<const OccupancyMap> map, double xy_res, int ntheta,
                             double max_cells = kMaxDenseCells);

}  // namespace amloc

#endif  // AMLOC_ENGINE_MAP_GRID_MAP_H_
