#include "engine/adaptive/coarse_map.h"

namespace amloc {

CoarseMap::CoarseMap(const GridMap& fine, const GridMap& coarse) : nx_(coarse.geometry.nx()) {
  const GridGeometry& f = fine.geometry;
  const GridGeometry& c = coarse.geometry;
  for (int ix = 0; ix < f.nx(); ++ix) column_.push_back(c.ColumnOf(f.CellCenterX(ix)));
  for (int iy = 0; iy < f.ny(); ++iy) row_.push_back(c.RowOf(f.CellCenterY(iy)));
  fine_columns_.assign(c.nx(), {0, -1});
  fine_rows_.assign(c.ny(), {0, -1});
  auto extend = [](std::pair<int, int>& range, int i) {
    if (range.first > range.second) range = {i, i};
    range.second = i;
  };
  for (int ix = 0; ix < f.nx(); ++ix) {
    if (column_[ix] >= 0) extend(fine_columns_[column_[ix]], ix);
  }
  for (int iy = 0; iy < f.ny(); ++iy) {
    if (row_[iy] >= 0) extend(fine_rows_[row_[iy]], iy);
  }
  bins_per_coarse_.assign(c.ntheta(), 0);
  for (int it = 0; it < f.ntheta(); ++it) {
    bin_.push_back(c.BinOf(f.BinTheta(it)));
    ++bins_per_coarse_[bin_.back()];
  }
  free_xy_.assign(static_cast<std::size_t>(c.nx()) * c.ny(), 0);
  for (int iy = 0; iy < f.ny(); ++iy) {
    for (int ix = 0; ix < f.nx(); ++ix) {
      if (!fine.IsFree(ix, iy) || column_[ix] < 0 || row_[iy] < 0) continue;
      if (!coarse.IsFree(column_[ix], row_[iy])) continue;
      ++free_xy_[static_cast<std::size_t>(row_[iy]) * nx_ + column_[ix]];
    }
  }
  identity_ = f.nx() == c.nx() && f.ny() == c.ny() && f.ntheta() == c.ntheta() &&
              f.xy_res() == c.xy_res() && f.origin_x() == c.origin_x() &&
              f.origin_y() == c.origin_y();
}

}  // namespace amloc
