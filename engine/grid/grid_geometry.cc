#include "engine/grid/grid_geometry.h"

#include <cmath>
#include <cstdio>
#include <string>

#include "engine/common/pose.h"

namespace amloc {

Result<GridGeometry> GridGeometry::Create(double origin_x, double origin_y, double xy_res, int nx,
                                          int ny, int ntheta, double max_cells) {
  if (!std::isfinite(xy_res) || xy_res <= 0) {
    return MakeError("", 0, "xy_res", "must be a positive number, got " + std::to_string(xy_res));
  }
  if (!std::isfinite(origin_x) || !std::isfinite(origin_y)) {
    return MakeError("", 0, "origin", "must be finite");
  }
  if (nx <= 0 || ny <= 0) {
    return MakeError("", 0, "size",
                     "grid must have at least one cell in x and y, got " + std::to_string(nx) +
                         " x " + std::to_string(ny));
  }
  if (ntheta <= 0 || ntheta > 36000) {
    return MakeError("", 0, "angles", "must be between 1 and 36000, got " + std::to_string(ntheta));
  }
  const double cells = static_cast<double>(nx) * ny * ntheta;
  if (cells > max_cells) {
    // The belief and its scratch copy alone take 8 bytes a cell.
    char detail[160];
    std::snprintf(detail, sizeof(detail),
                  " (its belief alone would need %.1f GiB); --xy-res %.3g would stay under it",
                  cells * 8 / 1073741824.0, xy_res * std::sqrt(cells / max_cells) * 1.05);
    return MakeError("", 0, "size",
                     "grid of " + std::to_string(nx) + " x " + std::to_string(ny) + " x " +
                         std::to_string(ntheta) + " cells exceeds the limit of " +
                         std::to_string(static_cast<long long>(max_cells)) + " cells" + detail);
  }
  GridGeometry g;
  g.origin_x_ = origin_x;
  g.origin_y_ = origin_y;
  g.xy_res_ = xy_res;
  g.nx_ = nx;
  g.ny_ = ny;
  g.ntheta_ = ntheta;
  g.theta_res_ = kTwoPi / ntheta;
  g.row_stride_ = PaddedRowStride(nx);
  return g;
}

int GridGeometry::ColumnOf(double x) const {
  const double f = std::floor((x - origin_x_) / xy_res_);
  return (f >= 0 && f < nx_) ? static_cast<int>(f) : -1;
}

int GridGeometry::RowOf(double y) const {
  const double f = std::floor((y - origin_y_) / xy_res_);
  return (f >= 0 && f < ny_) ? static_cast<int>(f) : -1;
}

int GridGeometry::BinOf(double theta) const {
  int bin = static_cast<int>(std::lround(WrapAngleTwoPi(theta) / theta_res_));
  return bin % ntheta_;
}

}  // namespace amloc
