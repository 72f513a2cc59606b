#include "engine/grid/belief_window.h"

#include <algorithm>
#include <cmath>

namespace amloc {
namespace {

// The cells a window walks: bins centre_it + dt for dt in [dt_lo, dt_hi] (wrapped
// around the circle), rows iy0…iy1 and columns ix0…ix1.
struct CellRange {
  int centre_it = 0, dt_lo = 0, dt_hi = -1;
  int iy0 = 0, iy1 = -1, ix0 = 0, ix1 = -1;
};

// Calls visit(dt, it, iy, ix, value) for every cell of `range`, by bin, then
// row, then column.
template <typename Visit>
void ForEachCell(const Belief& belief, const CellRange& range, Visit&& visit) {
  const int n = belief.geometry().ntheta();
  for (int dt = range.dt_lo; dt <= range.dt_hi; ++dt) {
    const int it = ((range.centre_it + dt) % n + n) % n;
    for (int iy = range.iy0; iy <= range.iy1; ++iy) {
      const float* row = belief.Row(it, iy);
      for (int ix = range.ix0; ix <= range.ix1; ++ix) visit(dt, it, iy, ix, row[ix]);
    }
  }
}

// Returns the index of the cell containing coordinate `v` along an axis from `origin`.
int CellOf(double v, double origin, double res) {
  return static_cast<int>(std::floor((v - origin) / res));
}

}  // namespace

WindowMoments MomentsAroundCell(const Belief& belief, int it, int iy, int ix, double radius_xy,
                                double radius_theta, WindowShape shape) {
  const GridGeometry& g = belief.geometry();
  const int rxy = static_cast<int>(std::floor(radius_xy / g.xy_res()));
  const int rth = std::min(static_cast<int>(std::floor(radius_theta / g.theta_res())),
                           (g.ntheta() - 1) / 2);
  CellRange range;
  range.centre_it = it;
  range.dt_lo = -rth;
  range.dt_hi = rth;
  range.iy0 = std::max(0, iy - rxy);
  range.iy1 = std::min(g.ny() - 1, iy + rxy);
  range.ix0 = std::max(0, ix - rxy);
  range.ix1 = std::min(g.nx() - 1, ix + rxy);
  WindowMoments m;
  ForEachCell(belief, range, [&](int dt, int, int cy, int cx, float value) {
    const double dx = (cx - ix) * g.xy_res(), dy = (cy - iy) * g.xy_res();
    if (shape == WindowShape::kDisc && dx * dx + dy * dy > radius_xy * radius_xy + 1e-12) return;
    const double w = value;
    if (w == 0) return;
    const Eigen::Vector3d d(dx, dy, dt * g.theta_res());
    m.mass += w;
    m.first += w * d;
    m.second += w * d * d.transpose();
  });
  return m;
}

double MassNearPose(const Belief& belief, const Pose2& pose, double radius_xy,
                    double radius_theta) {
  const GridGeometry& g = belief.geometry();
  const int rt = static_cast<int>(std::floor(radius_theta / g.theta_res()));
  CellRange range;
  range.centre_it = g.BinOf(pose.theta);
  range.dt_lo = -std::min(rt, g.ntheta() / 2);
  range.dt_hi = std::min(rt, (g.ntheta() - 1) / 2);
  range.ix0 = std::max(0, CellOf(pose.x - radius_xy, g.origin_x(), g.xy_res()));
  range.ix1 = std::min(g.nx() - 1, CellOf(pose.x + radius_xy, g.origin_x(), g.xy_res()));
  range.iy0 = std::max(0, CellOf(pose.y - radius_xy, g.origin_y(), g.xy_res()));
  range.iy1 = std::min(g.ny() - 1, CellOf(pose.y + radius_xy, g.origin_y(), g.xy_res()));
  double mass = 0;
  ForEachCell(belief, range, [&](int, int it, int iy, int ix, float value) {
    if (std::fabs(WrapAngle(g.BinTheta(it) - pose.theta)) > radius_theta) return;
    if (std::hypot(g.CellCenterX(ix) - pose.x, g.CellCenterY(iy) - pose.y) <= radius_xy) {
      mass += value;
    }
  });
  return mass;
}

}  // namespace amloc
