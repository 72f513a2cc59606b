// Hand-built grids for tests: geometries, free masks, range tables and beliefs.
#ifndef AMLOC_TESTS_SUPPORT_GRIDS_H_
#define AMLOC_TESTS_SUPPORT_GRIDS_H_

#include <cstdint>
#include <memory>

#include "engine/common/aligned_buffer.h"
#include "engine/grid/belief.h"
#include "engine/grid/grid_geometry.h"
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

}  // namespace amloc::test

#endif  // AMLOC_TESTS_SUPPORT_GRIDS_H_
