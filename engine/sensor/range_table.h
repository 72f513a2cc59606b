// The expected-range tables D: for every grid cell and heading, the range bin a
// beam would read in the map (docs/model.md §1, sensor update).
//
// Sensor k mounted at angle β_k reads, at cell (it, iy, ix), table
// `beam_table[k]` at slice (it + beam_offset[k]) mod ntheta. A table is cast for a
// canonical mount (the sensor's mount rotated back by beam_offset[k] bins), so
// sensors that differ only by whole angle bins — a radially mounted ring, the
// beams of a laser at the robot's origin — share one table.
#ifndef AMLOC_ENGINE_SENSOR_RANGE_TABLE_H_
#define AMLOC_ENGINE_SENSOR_RANGE_TABLE_H_

#include <cstdint>
#include <vector>

#include "engine/common/aligned_buffer.h"
#include "engine/map/grid_map.h"
#include "engine/sensor/sensor_rig.h"

namespace amloc {

// One table of range bins in the belief's layout ([θ][y][x], padded rows). Bins are
// stored as uint8 when the binning has at most 256 bins, else as uint16 (exactly
// one of the two buffers is filled). Cells that are not free hold bin 0.
struct RangeTable {
  BeamMount canonical_mount;
  AlignedBuffer<std::uint8_t> bins8;
  AlignedBuffer<std::uint16_t> bins16;

  bool wide() const { return bins16.size() > 0; }
  // Returns the bin at padded index `index`.
  int BinAt(std::size_t index) const { return wide() ? bins16[index] : bins8[index]; }
};

struct RangeTableSet {
  GridGeometry geometry;
  RangeBinning binning;
  std::vector<RangeTable> tables;
  std::vector<int> beam_table;   // per sensor: index into `tables`
  std::vector<int> beam_offset;  // per sensor: slice offset o_k in angle bins

  // Returns the expected range bin sensor `k` reads at cell (it, iy, ix).
  int ExpectedBin(int k, int it, int iy, int ix) const {
    const int slice = (it + beam_offset[k]) % geometry.ntheta();
    return tables[beam_table[k]].BinAt(geometry.Index(slice, iy, ix));
  }
};

// Returns the table layout of `rig` on `geometry`: which sensors share a table and
// at which offset. No table is allocated yet.
RangeTableSet PlanRangeTables(const GridGeometry& geometry, const SensorRig& rig);

// Returns the bytes per stored bin of `binning` (1 or 2).
inline int BytesPerBin(const RangeBinning& binning) { return binning.num_bins() > 256 ? 2 : 1; }

// Returns the tables of `rig` over the grid of `grid_map`, cast in parallel over
// rows with oneTBB. A sonar's cone minimum is taken over rays spaced at most a
// quarter of the cone apart; each ray starts where the sensor sits for that ray's
// heading, which differs from the true common origin by at most
// |mount|·sin(cone/2) (3.3 cm for the B21 ring).
RangeTableSet BuildRangeTables(const GridMap& grid_map, const SensorRig& rig);

// Returns the tables of `rig` for the cells of `grid_map` from (x0, y0) on, laid
// out over `window` (its cell (ix, iy) is the grid's (x0 + ix, y0 + iy)). Cast from
// the grid's own cell centres, so a window's bins equal the whole grid's bit for
// bit (a ray through a pixel corner would otherwise go either way).
RangeTableSet BuildWindowRangeTables(const GridMap& grid_map, const SensorRig& rig,
                                     const GridGeometry& window, int x0, int y0);

}  // namespace amloc

#endif  // AMLOC_ENGINE_SENSOR_RANGE_TABLE_H_
