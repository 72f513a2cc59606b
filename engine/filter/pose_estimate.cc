#include "engine/filter/pose_estimate.h"

#include <algorithm>
#include <cmath>

#include "engine/grid/belief_window.h"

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
  const double peak_theta = g.BinTheta(est.cell_it);
  // Moments relative to the peak cell, θ as the signed bin difference (on the circle).
  const WindowMoments m =
      MomentsAroundCell(belief, est.cell_it, est.cell_iy, est.cell_ix, window.radius_xy,
                        window.radius_theta, WindowShape::kDisc);
  const Eigen::Vector3d mean = m.Mean();
  est.mode_mass = m.mass;
  est.covariance = m.Covariance();
  est.pose = Pose2{g.CellCenterX(est.cell_ix) + mean.x(), g.CellCenterY(est.cell_iy) + mean.y(),
                   WrapAngle(peak_theta + mean.z())};
  return est;
}

}  // namespace amloc
