#include "engine/filter/pose_estimate.h"

#include <algorithm>
#include <cmath>

namespace amloc {

PoseEstimate EstimatePose(const Belief& belief, const ModeWindow& window) {
  return EstimatePoseAt(belief, PeakIndex(belief), window);
}

PoseEstimate EstimatePoseAt(const Belief& belief, std::size_t peak_index,
                            const ModeWindow& window) {
  const GridGeometry& g = belief.geometry();
  PoseEstimate est;
  est.cell_it = static_cast<int>(peak_index / g.slice_stride());
  est.cell_iy = static_cast<int>(peak_index % g.slice_stride() / g.row_stride());
  est.cell_ix = static_cast<int>(peak_index % g.row_stride());
  const int rxy = static_cast<int>(std::floor(window.radius_xy / g.xy_res()));
  const int rth = std::min(static_cast<int>(std::floor(window.radius_theta / g.theta_res())),
                           (g.ntheta() - 1) / 2);
  const double peak_theta = g.BinTheta(est.cell_it);
  // Moments relative to the peak cell, θ as the signed bin difference (on the circle).
  double mass = 0;
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  Eigen::Matrix3d second = Eigen::Matrix3d::Zero();
  for (int dt = -rth; dt <= rth; ++dt) {
    const int it = ((est.cell_it + dt) % g.ntheta() + g.ntheta()) % g.ntheta();
    for (int iy = std::max(0, est.cell_iy - rxy); iy <= std::min(g.ny() - 1, est.cell_iy + rxy);
         ++iy) {
      for (int ix = std::max(0, est.cell_ix - rxy); ix <= std::min(g.nx() - 1, est.cell_ix + rxy);
           ++ix) {
        const double dx = (ix - est.cell_ix) * g.xy_res(), dy = (iy - est.cell_iy) * g.xy_res();
        if (dx * dx + dy * dy > window.radius_xy * window.radius_xy + 1e-12) continue;
        const double w = belief.At(it, iy, ix);
        if (w == 0) continue;
        const Eigen::Vector3d d(dx, dy, dt * g.theta_res());
        mass += w;
        mean += w * d;
        second += w * d * d.transpose();
      }
    }
  }
  mean /= mass;
  est.mode_mass = mass;
  est.covariance = second / mass - mean * mean.transpose();
  est.pose = Pose2{g.CellCenterX(est.cell_ix) + mean.x(), g.CellCenterY(est.cell_iy) + mean.y(),
                   WrapAngle(peak_theta + mean.z())};
  return est;
}

}  // namespace amloc
