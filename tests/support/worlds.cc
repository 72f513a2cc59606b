#include "tests/support/worlds.h"

#include <catch2/catch.hpp>
#include <utility>

namespace amloc::test {

std::shared_ptr<const OccupancyMap> MapFromRows(const std::vector<std::string>& rows,
                                                double resolution) {
  auto map = std::make_shared<OccupancyMap>();
  map->height = static_cast<int>(rows.size());
  map->width = static_cast<int>(rows[0].size());
  map->resolution = resolution;
  map->cells.resize(static_cast<std::size_t>(map->width) * map->height);
  for (int row = 0; row < map->height; ++row) {
    const std::string& s = rows[map->height - 1 - row];
    REQUIRE(static_cast<int>(s.size()) == map->width);
    for (int col = 0; col < map->width; ++col) {
      map->cells[static_cast<std::size_t>(row) * map->width + col] =
          s[col] == '.' ? CellState::kFree
                        : (s[col] == '#' ? CellState::kOccupied : CellState::kUnknown);
    }
  }
  map->source = "hand-made";
  return map;
}

std::shared_ptr<const OccupancyMap> MapFromPixels(int width, int height, double resolution,
                                                  const std::function<char(int, int)>& pixel) {
  std::vector<std::string> rows;  // top row first
  for (int r = height - 1; r >= 0; --r) {
    std::string row;
    for (int c = 0; c < width; ++c) row.push_back(pixel(c, r));
    rows.push_back(row);
  }
  return MapFromRows(rows, resolution);
}

GridMap MakeGridMap(std::shared_ptr<const OccupancyMap> map, double xy_res, int ntheta) {
  Result<GridMap> grid = BuildGridMap(std::move(map), xy_res, ntheta);
  if (!grid.ok()) FAIL(grid.error().ToString());
  return std::move(grid).value();
}

}  // namespace amloc::test
