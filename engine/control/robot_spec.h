// The differential-drive robot every controller drives: its limits, its
// velocity, and the circular arc a velocity drives.
#ifndef AMLOC_ENGINE_CONTROL_ROBOT_SPEC_H_
#define AMLOC_ENGINE_CONTROL_ROBOT_SPEC_H_

#include "engine/common/pose.h"

namespace amloc {

// A differential-drive robot: a disc with speed and acceleration limits (B21-like).
struct RobotSpec {
  double radius = 0.26;                             // metres (the B21 is 52 cm across)
  double max_speed = 0.5;                           // m/s, forward only
  double max_turn_rate = DegreesToRadians(90.0);    // rad/s
  double max_accel = 0.8;                           // m/s²
  double max_turn_accel = DegreesToRadians(180.0);  // rad/s²
  double safety_margin = 0.05;  // metres the velocity filter keeps free around the disc
};

// Translational (m/s, ≥ 0) and rotational (rad/s, counter-clockwise) velocity.
struct Velocity {
  double v = 0;
  double w = 0;
};

// Returns the pose after driving the arc (v, w) for `t` seconds from `p`.
Pose2 DriveArc(const Pose2& p, double v, double w, double t);

}  // namespace amloc

#endif  // AMLOC_ENGINE_CONTROL_ROBOT_SPEC_H_
