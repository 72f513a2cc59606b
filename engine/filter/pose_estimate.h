// The point estimate of a belief: its most likely cell, refined by the mean and
// covariance of the mass around it (the mode), with angles averaged on the circle.
#ifndef AMLOC_ENGINE_FILTER_POSE_ESTIMATE_H_
#define AMLOC_ENGINE_FILTER_POSE_ESTIMATE_H_

#include <Eigen/Core>

#include "engine/common/pose.h"
#include "engine/grid/belief.h"

namespace amloc {

struct PoseEstimate {
  Pose2 pose;                                 // grid frame
  Eigen::Matrix3d covariance;                 // of (x, y, θ) within the mode window
  double mode_mass = 0;                       // belief mass inside the mode window
  int cell_it = 0, cell_iy = 0, cell_ix = 0;  // the most likely cell
};

// The mode window: cells within `radius_xy` metres and `radius_theta` radians of
// the most likely cell.
struct ModeWindow {
  double radius_xy = 0.5;
  double radius_theta = DegreesToRadians(15.0);
};

// Returns the estimate of `belief` (which must hold some mass). Ties for the most
// likely cell go to the lowest index, so the result is deterministic.
PoseEstimate EstimatePose(const Belief& belief, const ModeWindow& window = ModeWindow());
// Returns the estimate around the most likely cell `peak_index` (a padded index,
// as FilterBackend::ArgMax gives it), without searching for it.
PoseEstimate EstimatePoseAt(const Belief& belief, std::size_t peak_index,
                            const ModeWindow& window = ModeWindow());

}  // namespace amloc

#endif  // AMLOC_ENGINE_FILTER_POSE_ESTIMATE_H_
