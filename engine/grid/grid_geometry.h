// The (x, y, θ) position grid: where cells lie in the world and how they are laid
// out in memory.
//
// Layout (docs/model.md §2): index (it, iy, ix) with x contiguous; each row holds
// `row_stride()` floats (nx rounded up to a multiple of 16, so a row is a whole
// number of 64-byte lines); a θ slice holds ny rows. Cell (ix, iy) covers
// [origin_x + ix·res, origin_x + (ix+1)·res) × [origin_y + iy·res, …); angle bin it
// is centred on θ = it·2π/ntheta.
#ifndef AMLOC_ENGINE_GRID_GRID_GEOMETRY_H_
#define AMLOC_ENGINE_GRID_GRID_GEOMETRY_H_

#include <cstddef>
#include <cstdint>

#include "engine/common/status.h"

namespace amloc {

// Floats per padded row for `nx` cells: the next multiple of 16 (64 bytes).
inline std::size_t PaddedRowStride(int nx) { return (static_cast<std::size_t>(nx) + 15) / 16 * 16; }

// The most cells a dense belief may have; a grid held sparsely (engine/adaptive)
// may have up to kMaxSparseCells.
inline constexpr double kMaxDenseCells = 2147483648.0;
inline constexpr double kMaxSparseCells = 1099511627776.0;

class GridGeometry {
 public:
  GridGeometry() = default;

  // Returns the geometry, or an error when a size is non-positive or absurd
  // (more than `max_cells`: 2^31 for a grid held densely) or the resolution is not
  // a positive finite number.
  static Result<GridGeometry> Create(double origin_x, double origin_y, double xy_res, int nx,
                                     int ny, int ntheta, double max_cells = kMaxDenseCells);

  double origin_x() const { return origin_x_; }
  double origin_y() const { return origin_y_; }
  double xy_res() const { return xy_res_; }
  int nx() const { return nx_; }
  int ny() const { return ny_; }
  int ntheta() const { return ntheta_; }
  // Angle bin width in radians.
  double theta_res() const { return theta_res_; }
  std::size_t row_stride() const { return row_stride_; }
  std::size_t slice_stride() const { return row_stride_ * static_cast<std::size_t>(ny_); }
  // Elements of a padded (θ, y, x) array.
  std::size_t padded_size() const { return slice_stride() * static_cast<std::size_t>(ntheta_); }
  // Number of real cells nx·ny·ntheta.
  std::size_t cells() const {
    return static_cast<std::size_t>(nx_) * static_cast<std::size_t>(ny_) * ntheta_;
  }

  // Returns the offset of cell (it, iy, ix) in a padded array.
  std::size_t Index(int it, int iy, int ix) const {
    return static_cast<std::size_t>(it) * slice_stride() +
           static_cast<std::size_t>(iy) * row_stride_ + static_cast<std::size_t>(ix);
  }
  // Returns the world x of the centre of column `ix`.
  double CellCenterX(int ix) const { return origin_x_ + (ix + 0.5) * xy_res_; }
  // Returns the world y of the centre of row `iy`.
  double CellCenterY(int iy) const { return origin_y_ + (iy + 0.5) * xy_res_; }
  // Returns the heading (radians, in [0, 2π)) at the centre of angle bin `it`.
  double BinTheta(int it) const { return it * theta_res_; }
  // Returns the column containing world x, or -1 when outside.
  int ColumnOf(double x) const;
  // Returns the row containing world y, or -1 when outside.
  int RowOf(double y) const;
  // Returns the angle bin whose centre is nearest to `theta` (any real angle).
  int BinOf(double theta) const;

 private:
  double origin_x_ = 0, origin_y_ = 0, xy_res_ = 1, theta_res_ = 1;
  int nx_ = 0, ny_ = 0, ntheta_ = 0;
  std::size_t row_stride_ = 0;
};

}  // namespace amloc

#endif  // AMLOC_ENGINE_GRID_GRID_GEOMETRY_H_
