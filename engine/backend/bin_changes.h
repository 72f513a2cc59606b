// The exact range histograms of every sensor that shares one range table, from
// where the table's bin changes along θ (docs/model.md §1, exact expected entropy).
//
// Along θ at a fixed cell (x, y) the expected bin is piecewise constant: a wall
// stays in a beam over many headings. With P(β) = Σ_{θ<β} Bel(θ) the prefix sum
// of the belief over θ at that cell, a run [α0, α1) of bin d read by a sensor at
// slice offset o adds P(α1 − o) − P(α0 − o) to A_d. So each change of bin, from
// d_prev to d_next at table slice α, adds +P(α − o) to A_{d_prev} and −P(α − o) to
// A_{d_next}, and the run that wraps past β = n − 1 adds the cell's whole column
// mass to its bin. The work is one pass over Bel plus one step per sensor and
// change: a few times fewer than one per sensor and cell.
#ifndef AMLOC_ENGINE_BACKEND_BIN_CHANGES_H_
#define AMLOC_ENGINE_BACKEND_BIN_CHANGES_H_

#include <cstdint>
#include <vector>

#include "engine/grid/grid_geometry.h"
#include "engine/sensor/range_table.h"
#include "kernels/histogram_kernels.h"

namespace amloc {

// Where one table's bin changes between slices α − 1 and α (circularly), per
// block of whole rows and per α, as groups of cells that add (+1: the bin the
// run ended in) or subtract (−1: the bin the next run starts in) P at the same
// bin. Grouping turns a scatter of two additions per change into gathered sums
// in registers and one addition per group: consecutive changes along a wall hit
// the same bins, and scattered additions to one bin wait on each other.
struct BinChanges {
  // One group: cells [previous group's end or the list's start, end) add
  // sign · P to bin `bin`.
  using Group = kernels::CellGroup;

  int block_rows = 0;  // rows per block; the last block may have fewer
  int blocks = 0;
  int ntheta = 0;
  std::size_t block_stride = 0;             // cells per block: block_rows × row stride
  std::vector<std::uint32_t> group_starts;  // blocks × ntheta + 1 starts into groups
  std::vector<std::uint32_t> cell_starts;   // blocks × ntheta + 1 starts into cells
  std::vector<Group> groups;
  std::vector<std::uint32_t> cells;  // each cell's offset within its block's rows

  // Returns the index of block `b` at slice `alpha` into the starts.
  std::size_t ListOf(int b, int alpha) const {
    return static_cast<std::size_t>(b) * ntheta + alpha;
  }
};

// Returns the changes of `table` (bins < num_bins) over `geometry` in blocks of
// `block_rows` rows. Every cell counts, padding included (padding and non-free
// cells hold bin 0).
BinChanges FindBinChanges(const RangeTable& table, const GridGeometry& geometry, int block_rows,
                          int num_bins);

// The rows of each belief slice that may hold mass; rows outside are zero.
struct SliceRows {
  int first = 0;
  int last = -1;
};

// Adds to hist[k · num_bins + d] (k < offsets.size()) the mass of Bel over the
// cells of block `b` whose bin in `table` at slice (it + offsets[k]) mod ntheta is
// d, accumulated in double in a fixed order. `belief` is in the geometry's padded
// layout, `rows[it]` bounds the rows of slice it that hold mass, and `prefix` has
// room for changes.block_stride doubles (scratch).
void AddBlockHistograms(const BinChanges& changes, int b, const RangeTable& table,
                        const GridGeometry& geometry, const float* belief,
                        const std::vector<SliceRows>& rows, const std::vector<int>& offsets,
                        int num_bins, double* prefix, double* hist);

// Returns n / K when the K offsets are a full ring, offsets[k] ≡ offsets[0] + k·n/K
// (mod n) with K > 1 dividing n (a sonar ring), else 0.
int RingStep(const std::vector<int>& offsets, int n);

// AddBlockHistograms for the sensors of a ring (step = RingStep(offsets, n) > 0)
// over blocks of one row: sensor k reads table slice α at β = α − offsets[0] −
// k·step, so every β a list is read at shares β mod step, and the prefix sums kept
// for every β, K contiguous doubles per cell (β = r + step·j at [r][cell][j]), give
// all sensors' sums of a group in one pass of vector additions. `prefix` has room
// for (n + 1) × changes.block_stride doubles, `ring` for K × num_bins (scratch).
void AddRowHistogramsOfRing(const BinChanges& changes, int b, const RangeTable& table,
                            const GridGeometry& geometry, const float* belief,
                            const std::vector<SliceRows>& rows, const std::vector<int>& offsets,
                            int step, int num_bins, double* prefix, double* ring, double* hist);

}  // namespace amloc

#endif  // AMLOC_ENGINE_BACKEND_BIN_CHANGES_H_
