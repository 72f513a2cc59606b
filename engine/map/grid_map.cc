// Resampling an occupancy map to the position grid.
#include "engine/map/grid_map.h"

#include <algorithm>
#include <climits>
#include <cmath>
#include <string>
#include <vector>

namespace amloc {
namespace {

// Tolerance, in map pixels, under which a cell boundary counts as lying on a pixel
// boundary, so that rounding does not make a cell overlap a neighbouring pixel.
constexpr double kBoundaryTolerance = 1e-9;

// The range of map pixels [first, last] that a grid cell interval overlaps with a
// positive length, along one axis.
struct PixelSpan {
  long first;
  long last;
};

// Returns the pixel span of the map-frame interval [a, b) for pixels of size `res`.
PixelSpan SpanOf(double a, double b, double res) {
  return {static_cast<long>(std::floor(a / res + kBoundaryTolerance)),
          static_cast<long>(std::ceil(b / res - kBoundaryTolerance)) - 1};
}

}  // namespace

Pose2 GridMap::WorldToGrid(const Pose2& world) const {
  return Compose(Inverse(map_to_world), world);
}

Pose2 GridMap::GridToWorld(const Pose2& grid) const { return Compose(map_to_world, grid); }

Result<GridMap> BuildGridMap(std::shared_ptr<const OccupancyMap> map, double xy_res, int ntheta,
                             double max_cells) {
  if (map == nullptr) return MakeError("", 0, "map", "no map given");
  const OccupancyMap& m = *map;
  if (!std::isfinite(xy_res) || xy_res <= 0) {
    return MakeError(m.source, 0, "xy_res",
                     "must be a positive number, got " + std::to_string(xy_res));
  }
  if (m.width <= 0 || m.height <= 0 || !(m.resolution > 0) || !std::isfinite(m.resolution) ||
      m.cells.size() != static_cast<std::size_t>(m.width) * m.height) {
    return MakeError(m.source, 0, "map", "map is empty or inconsistent");
  }

  // Bounding box of the free pixels.
  int col_min = m.width, col_max = -1, row_min = m.height, row_max = -1;
  for (int row = 0; row < m.height; ++row) {
    for (int col = 0; col < m.width; ++col) {
      if (m.cells[static_cast<std::size_t>(row) * m.width + col] != CellState::kFree) continue;
      col_min = std::min(col_min, col);
      col_max = std::max(col_max, col);
      row_min = std::min(row_min, row);
      row_max = std::max(row_max, row);
    }
  }
  if (col_max < 0) return MakeError(m.source, 0, "map", "the map has no free pixel");

  // Grid cells on multiples of xy_res in the map frame, covering the box plus one
  // cell each side (those border cells hold no free pixel, so they are never free).
  const double tol = kBoundaryTolerance;
  const double ix_lo = std::floor(col_min * m.resolution / xy_res + tol) - 1;
  const double ix_hi = std::ceil((col_max + 1) * m.resolution / xy_res - tol) + 1;
  const double iy_lo = std::floor(row_min * m.resolution / xy_res + tol) - 1;
  const double iy_hi = std::ceil((row_max + 1) * m.resolution / xy_res - tol) + 1;
  const double nx_d = ix_hi - ix_lo, ny_d = iy_hi - iy_lo;
  if (!(nx_d <= INT_MAX) || !(ny_d <= INT_MAX)) {
    return MakeError(m.source, 0, "xy_res",
                     "a " + std::to_string(xy_res) + " m grid over this map is too large");
  }
  const int nx = static_cast<int>(nx_d), ny = static_cast<int>(ny_d);
  Result<GridGeometry> geometry =
      GridGeometry::Create(ix_lo * xy_res, iy_lo * xy_res, xy_res, nx, ny, ntheta, max_cells);
  if (!geometry.ok()) return geometry.error();
  const GridGeometry& g = geometry.value();

  // Pixel spans of every grid column and row; a span leaving the map is not free.
  std::vector<PixelSpan> col_spans(nx), row_spans(ny);
  for (int ix = 0; ix < nx; ++ix) {
    const double a = (ix_lo + ix) * xy_res;
    col_spans[ix] = SpanOf(a, a + xy_res, m.resolution);
  }
  for (int iy = 0; iy < ny; ++iy) {
    const double a = (iy_lo + iy) * xy_res;
    row_spans[iy] = SpanOf(a, a + xy_res, m.resolution);
  }
  auto inside = [](const PixelSpan& s, int n) {
    return s.first >= 0 && s.last < n && s.first <= s.last;
  };

  // Pass 1: per map row and grid column, are all the column's pixels free?
  // Only rows that some grid row reads are needed; all rows are cheap enough.
  std::vector<std::uint8_t> row_free(static_cast<std::size_t>(m.height) * nx, 0);
  for (int row = 0; row < m.height; ++row) {
    const CellState* cells = m.cells.data() + static_cast<std::size_t>(row) * m.width;
    std::uint8_t* out = row_free.data() + static_cast<std::size_t>(row) * nx;
    for (int ix = 0; ix < nx; ++ix) {
      const PixelSpan& s = col_spans[ix];
      if (!inside(s, m.width)) continue;
      bool all_free = true;
      for (long c = s.first; c <= s.last && all_free; ++c) all_free = cells[c] == CellState::kFree;
      out[ix] = all_free ? 1 : 0;
    }
  }

  // Pass 2: a cell is free when every map row it overlaps is free over its columns.
  GridMap grid;
  grid.geometry = g;
  grid.free = AlignedBuffer<std::uint8_t>(g.row_stride() * static_cast<std::size_t>(ny));
  for (int iy = 0; iy < ny; ++iy) {
    const PixelSpan& s = row_spans[iy];
    if (!inside(s, m.height)) continue;
    std::uint8_t* out = grid.free.data() + static_cast<std::size_t>(iy) * g.row_stride();
    for (int ix = 0; ix < nx; ++ix) {
      bool all_free = true;
      for (long r = s.first; r <= s.last && all_free; ++r) {
        all_free = row_free[static_cast<std::size_t>(r) * nx + ix] != 0;
      }
      if (all_free) {
        out[ix] = 1;
        ++grid.free_cells;
      }
    }
  }
  grid.map = std::move(map);
  grid.map_to_world = Pose2{grid.map->origin_x, grid.map->origin_y, grid.map->origin_yaw};
  return grid;
}

}  // namespace amloc
