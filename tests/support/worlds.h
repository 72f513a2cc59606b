// Small hand-made worlds: occupancy maps drawn as rows of text, and their grids.
#ifndef AMLOC_TESTS_SUPPORT_WORLDS_H_
#define AMLOC_TESTS_SUPPORT_WORLDS_H_

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "engine/map/grid_map.h"
#include "engine/map/occupancy_map.h"

namespace amloc::test {

// Returns a map from rows of '.' free, '#' occupied, '?' unknown; the first
// string is the top row (highest y), as in an image.
std::shared_ptr<const OccupancyMap> MapFromRows(const std::vector<std::string>& rows,
                                                double resolution);

// Returns a `width` × `height` map whose pixel (c, r), row r counted from the
// bottom (lowest y), is `pixel(c, r)`: '.' free, '#' occupied, '?' unknown.
std::shared_ptr<const OccupancyMap> MapFromPixels(int width, int height, double resolution,
                                                  const std::function<char(int, int)>& pixel);

// Returns the grid map of `map` (aborts the test case on error).
GridMap MakeGridMap(std::shared_ptr<const OccupancyMap> map, double xy_res, int ntheta);

}  // namespace amloc::test

#endif  // AMLOC_TESTS_SUPPORT_WORLDS_H_
