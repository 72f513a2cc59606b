#include "engine/grid/belief.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <vector>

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

namespace {

struct Peak {
  float value = -1;
  std::size_t index = 0;
};

}  // namespace

std::size_t PeakIndex(const Belief& belief) {
  const GridGeometry& g = belief.geometry();
  // The largest cell of each slice, searched in parallel, then the first of them.
  std::vector<Peak> per_slice(g.ntheta());
  tbb::parallel_for(tbb::blocked_range<int>(0, g.ntheta(), 1),
                    [&](const tbb::blocked_range<int>& r) {
                      for (int it = r.begin(); it != r.end(); ++it) {
                        Peak best;
                        for (int iy = 0; iy < g.ny(); ++iy) {
                          const float* row = belief.Row(it, iy);
                          for (int ix = 0; ix < g.nx(); ++ix) {
                            if (row[ix] > best.value) best = Peak{row[ix], g.Index(it, iy, ix)};
                          }
                        }
                        per_slice[it] = best;
                      }
                    });
  Peak best;
  for (const Peak& p : per_slice) {
    if (p.value > best.value) best = p;
  }
  return best.index;
}

}  // namespace amloc
