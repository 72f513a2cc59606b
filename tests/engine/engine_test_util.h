// Helpers shared by the engine tests: hand-built grids, maps and backends.
#ifndef AMLOC_TESTS_ENGINE_ENGINE_TEST_UTIL_H_
#define AMLOC_TESTS_ENGINE_ENGINE_TEST_UTIL_H_

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "engine/common/aligned_buffer.h"
#include "engine/backend/filter_backend.h"
#include "engine/grid/belief.h"
#include "engine/grid/grid_geometry.h"
#include "engine/map/grid_map.h"
#include "engine/map/occupancy_map.h"
#include "engine/sensor/range_table.h"

namespace amloc::test {

// Returns the geometry (aborts the test case when Create refuses it).
GridGeometry MakeGeometry(int nx, int ny, int ntheta, double xy_res = 0.1, double origin_x = 0,
                          double origin_y = 0);

// Returns an [y][x] mask with the geometry's row stride, every real cell free.
AlignedBuffer<std::uint8_t> AllFreeMask(const GridGeometry& g);

// Returns a range table set with the geometry and no tables (enough for motion).
std::shared_ptr<const RangeTableSet> NoTables(const GridGeometry& g);

// Returns a set of `tables` random tables (uint8, or uint16 when the binning has
// more than 256 bins) over `g`, and `beams` sensors spread over them with random
// slice offsets; non-free cells hold bin 0.
std::shared_ptr<const RangeTableSet> RandomTables(const GridGeometry& g,
                                                  const AlignedBuffer<std::uint8_t>& mask,
                                                  const RangeBinning& binning, int tables,
                                                  int beams, std::uint32_t seed);

// Returns a mask with about `free_fraction` of the cells free, at random.
AlignedBuffer<std::uint8_t> RandomMask(const GridGeometry& g, double free_fraction,
                                       std::uint32_t seed);

// Returns a normalised belief with random positive values on free cells.
Belief RandomBelief(const GridGeometry& g, const AlignedBuffer<std::uint8_t>& mask,
                    std::uint32_t seed);

// Returns the backends under test by name: "reference", "cpu1", "cpu2" (threads).
std::unique_ptr<ComputeBackend> MakeBackend(const std::string& name,
                                           std::shared_ptr<const RangeTableSet> tables,
                                           const AlignedBuffer<std::uint8_t>& mask);

// Returns max |a − b| over real cells divided by max |a| (0 when both are zero).
double MaxRelativeDifference(const Belief& a, const Belief& b);

// Returns Σ Bel over the real cells, in double.
double Mass(const Belief& b);

// Mass-weighted moments of a belief: means and variances in cells / bins. θ is
// measured as the signed bin offset from `theta_ref` on the circle.
struct Moments {
  double mean_x = 0, mean_y = 0, mean_t = 0;
  double var_x = 0, var_y = 0, var_t = 0;
};
Moments ComputeMoments(const Belief& b, int theta_ref = 0);

// Returns a map from rows of '.' free, '#' occupied, '?' unknown; the first
// string is the top row (highest y), as in an image.
std::shared_ptr<const OccupancyMap> MapFromRows(const std::vector<std::string>& rows,
                                                double resolution);

// Returns the grid map of `map` (aborts the test case on error).
GridMap MakeGridMap(std::shared_ptr<const OccupancyMap> map, double xy_res, int ntheta);

}  // namespace amloc::test

#endif  // AMLOC_TESTS_ENGINE_ENGINE_TEST_UTIL_H_
