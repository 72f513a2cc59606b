// How the cells of a coarse grid cover those of the fine grid over the same map:
// the coarse column, row and angle bin of every fine one, and how many free fine
// cells each coarse cell holds, so mass can be spread from one level to the other.
#ifndef AMLOC_ENGINE_ADAPTIVE_COARSE_MAP_H_
#define AMLOC_ENGINE_ADAPTIVE_COARSE_MAP_H_

#include <utility>
#include <vector>

#include "engine/map/grid_map.h"

namespace amloc {

class CoarseMap {
 public:
  CoarseMap() = default;
  // The cover of `fine` by `coarse` (both grids of the same map).
  CoarseMap(const GridMap& fine, const GridMap& coarse);

  // Returns the coarse column of fine column `ix` (−1 outside the coarse grid).
  int Column(int ix) const { return column_[ix]; }
  int Row(int iy) const { return row_[iy]; }
  int Bin(int it) const { return bin_[it]; }
  // Returns the first and last fine column in coarse column `cx` (first > last: none).
  std::pair<int, int> FineColumns(int cx) const { return fine_columns_[cx]; }
  std::pair<int, int> FineRows(int cy) const { return fine_rows_[cy]; }
  // Returns how many free fine cells (every heading) lie in coarse cell (ct, cy, cx):
  // the free (x, y) cells times the fine bins of ct.
  double FineCells(int ct, int cy, int cx) const {
    return static_cast<double>(free_xy_[static_cast<std::size_t>(cy) * nx_ + cx]) *
           bins_per_coarse_[ct];
  }
  // Returns whether the two grids are the same (every fine cell is its own coarse cell).
  bool identity() const { return identity_; }

 private:
  std::vector<int> column_, row_, bin_;
  std::vector<std::pair<int, int>> fine_columns_, fine_rows_;
  std::vector<int> free_xy_;          // per coarse (x, y) cell: free fine (x, y) cells inside
  std::vector<int> bins_per_coarse_;  // per coarse bin: fine bins inside
  int nx_ = 0;
  bool identity_ = false;
};

}  // namespace amloc

#endif  // AMLOC_ENGINE_ADAPTIVE_COARSE_MAP_H_
