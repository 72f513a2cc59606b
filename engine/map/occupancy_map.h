// A 2-D occupancy map at its own resolution, as loaded from a file.
#ifndef AMLOC_ENGINE_MAP_OCCUPANCY_MAP_H_
#define AMLOC_ENGINE_MAP_OCCUPANCY_MAP_H_

#include <cstdint>
#include <string>
#include <vector>

namespace amloc {

enum class CellState : std::uint8_t { kFree = 0, kOccupied = 1, kUnknown = 2 };

// Pixel (col, row) covers [col·res, (col+1)·res) × [row·res, (row+1)·res) in the map
// frame, whose origin is the lower-left corner of pixel (0, 0). Row 0 is the
// lowest y (the bottom image row). The map frame sits at `origin_x, origin_y`
// rotated by `origin_yaw` in the world.
struct OccupancyMap {
  int width = 0;
  int height = 0;
  double resolution = 0;  // metres per pixel
  double origin_x = 0, origin_y = 0, origin_yaw = 0;
  std::vector<CellState> cells;  // row-major, size width·height
  std::string source;            // file the map came from

  // Returns the state of pixel (col, row); outside the map is kUnknown.
  CellState At(int col, int row) const {
    if (col < 0 || row < 0 || col >= width || row >= height) return CellState::kUnknown;
    return cells[static_cast<std::size_t>(row) * width + col];
  }
};

}  // namespace amloc

#endif  // AMLOC_ENGINE_MAP_OCCUPANCY_MAP_H_
