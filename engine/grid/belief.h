// The position probability grid Bel(x, y, θ): one float per cell, laid out as
// GridGeometry describes ([θ][y][x], padded rows, 64-byte aligned).
#ifndef AMLOC_ENGINE_GRID_BELIEF_H_
#define AMLOC_ENGINE_GRID_BELIEF_H_

#include <cstddef>
#include <cstdint>

#include "engine/common/aligned_buffer.h"
#include "engine/grid/grid_geometry.h"

namespace amloc {

class Belief {
 public:
  Belief() = default;
  // A belief of zeros over `geometry` (padding included); throws std::bad_alloc
  // when memory is short.
  explicit Belief(const GridGeometry& geometry)
      : geometry_(geometry), values_(geometry.padded_size()) {}

  const GridGeometry& geometry() const { return geometry_; }
  float* data() { return values_.data(); }
  const float* data() const { return values_.data(); }
  // Returns a pointer to the first cell of row (it, iy).
  float* Row(int it, int iy) { return values_.data() + geometry_.Index(it, iy, 0); }
  const float* Row(int it, int iy) const { return values_.data() + geometry_.Index(it, iy, 0); }
  float& At(int it, int iy, int ix) { return values_[geometry_.Index(it, iy, ix)]; }
  float At(int it, int iy, int ix) const { return values_[geometry_.Index(it, iy, ix)]; }
  // Sets every cell to zero.
  void Clear() { values_.Clear(); }

 private:
  GridGeometry geometry_;
  AlignedBuffer<float> values_;
};

// Returns the belief that is uniform over the free cells of `free_mask` (an
// [y][x] array with the geometry's row stride, 1 = free) and zero elsewhere; all
// zero when no cell is free.
Belief UniformBelief(const GridGeometry& geometry, const std::uint8_t* free_mask);

// Returns Σ Bel over all cells, accumulated in double row by row in index order.
double TotalMass(const Belief& belief);

// Returns the padded index of the most likely cell, lowest index on ties.
std::size_t PeakIndex(const Belief& belief);

}  // namespace amloc

#endif  // AMLOC_ENGINE_GRID_BELIEF_H_
