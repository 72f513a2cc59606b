#include "engine/grid/belief.h"

namespace amloc {

Belief UniformBelief(const GridGeometry& geometry, const std::uint8_t* free_mask) {
  Belief belief(geometry);
  std::size_t free_cells = 0;
  for (int iy = 0; iy < geometry.ny(); ++iy) {
    for (int ix = 0; ix < geometry.nx(); ++ix) {
      free_cells += free_mask[iy * geometry.row_stride() + ix] != 0;
    }
  }
  if (free_cells == 0) return belief;
  const float value =
      static_cast<float>(1.0 / (static_cast<double>(free_cells) * geometry.ntheta()));
  for (int it = 0; it < geometry.ntheta(); ++it) {
    for (int iy = 0; iy < geometry.ny(); ++iy) {
      float* row = belief.Row(it, iy);
      const std::uint8_t* mask = free_mask + iy * geometry.row_stride();
      for (int ix = 0; ix < geometry.nx(); ++ix) row[ix] = mask[ix] ? value : 0.0f;
    }
  }
  return belief;
}

double TotalMass(const Belief& belief) {
  const GridGeometry& g = belief.geometry();
  double total = 0;
  for (int it = 0; it < g.ntheta(); ++it) {
    for (int iy = 0; iy < g.ny(); ++iy) {
      const float* row = belief.Row(it, iy);
      double row_sum = 0;
      for (int ix = 0; ix < g.nx(); ++ix) row_sum += row[ix];
      total += row_sum;
    }
  }
  return total;
}

}  // namespace amloc
