#include "engine/sensor/ray_cast.h"

#include <cmath>
#include <limits>

namespace amloc {

double CastRay(const OccupancyMap& map, double x, double y, double angle, double max_range) {
  const double res = map.resolution;
  // Work in pixel units: u, v are continuous pixel coordinates.
  const double u = x / res, v = y / res;
  int col = static_cast<int>(std::floor(u));
  int row = static_cast<int>(std::floor(v));
  if (map.At(col, row) != CellState::kFree) return 0.0;
  const double dx = std::cos(angle), dy = std::sin(angle);
  const double reach = max_range / res;
  const double inf = std::numeric_limits<double>::infinity();
  const int step_col = dx > 0 ? 1 : -1;
  const int step_row = dy > 0 ? 1 : -1;
  // Distance along the ray to the next vertical / horizontal pixel boundary.
  double next_col_t = dx != 0 ? ((dx > 0 ? col + 1 - u : u - col) / std::fabs(dx)) : inf;
  double next_row_t = dy != 0 ? ((dy > 0 ? row + 1 - v : v - row) / std::fabs(dy)) : inf;
  const double col_t_step = dx != 0 ? 1.0 / std::fabs(dx) : inf;
  const double row_t_step = dy != 0 ? 1.0 / std::fabs(dy) : inf;
  while (true) {
    double t;
    if (next_col_t < next_row_t) {
      t = next_col_t;
      col += step_col;
      next_col_t += col_t_step;
    } else {
      t = next_row_t;
      row += step_row;
      next_row_t += row_t_step;
    }
    if (t >= reach) return max_range;
    if (map.At(col, row) != CellState::kFree) return t * res;
  }
}

}  // namespace amloc
