// The odometry motion model P_a(l | l') of eq. (1) on the grid: rotate, translate,
// rotate, with Gaussian noise growing with the motion (Thrun, Burgard, Fox,
// "Probabilistic Robotics", §5.4), discretised into a MotionPlan.
#ifndef AMLOC_ENGINE_FILTER_MOTION_MODEL_H_
#define AMLOC_ENGINE_FILTER_MOTION_MODEL_H_

#include <vector>

#include "engine/backend/motion_plan.h"
#include "engine/common/pose.h"
#include "engine/grid/grid_geometry.h"

namespace amloc {

// Noise of the rotate–translate–rotate model; standard deviations grow linearly
// with the motion, plus a floor that covers the grid's discretisation.
struct OdometryNoise {
  double rot_per_rot = 0.1;                        // rad of rotation noise per rad turned
  double rot_per_trans = 0.05;                     // rad of rotation noise per metre driven
  double trans_per_trans = 0.1;                    // metres of translation noise per metre driven
  double trans_per_rot = 0.05;                     // metres of translation noise per rad turned
  double min_xy_sigma = 0.03;                      // metres, applied whenever the robot moved
  double min_theta_sigma = DegreesToRadians(0.5);  // rad, applied whenever it moved
};

// An odometry increment as rotate (rot1), translate (trans), rotate (rot2).
struct OdometryIncrement {
  double rot1 = 0;
  double trans = 0;
  double rot2 = 0;
};

// Returns the increment that takes odometry pose `from` to `to`.
OdometryIncrement IncrementBetween(const Pose2& from, const Pose2& to);

// Returns the plan of `increment` on `geometry` under `noise`. Sub-cell shifts
// are split between neighbouring cells (bilinear), and Gaussians are sampled at
// whole cells within 3σ and normalised, so every kernel sums to 1.
MotionPlan PlanMotion(const OdometryIncrement& increment, const OdometryNoise& noise,
                      const GridGeometry& geometry);

// Returns the kernel that shifts by `shift` cells (bilinear split) blurred by a
// Gaussian of `sigma` cells (none when sigma is 0).
ShiftKernel MakeShiftKernel(double shift, double sigma);

}  // namespace amloc

#endif  // AMLOC_ENGINE_FILTER_MOTION_MODEL_H_
