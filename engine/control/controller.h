// The interface between a robot and whatever decides its velocities: what a
// controller sees at one control step, and what it answers. The simulator's
// scripted controllers (engine/sim) and active navigation's path follower
// (engine/nav) both implement it.
#ifndef AMLOC_ENGINE_CONTROL_CONTROLLER_H_
#define AMLOC_ENGINE_CONTROL_CONTROLLER_H_

#include <optional>
#include <string>

#include "engine/common/pose.h"
#include "engine/control/clearance_map.h"
#include "engine/control/robot_spec.h"

namespace amloc {

// What a controller sees at one control step. The local controller perceives its
// surroundings through `clearance` around the true pose (as a real robot does
// through its range sensors); goals given relative to the robot are tracked on
// odometry, as a real driver would.
struct ControlContext {
  Pose2 truth;
  Pose2 odom;
  Velocity current;
  double time = 0;
  const ClearanceMap* clearance = nullptr;
  const RobotSpec* robot = nullptr;
  // The bumper: set the step after it stopped the robot, the bearing (robot
  // frame, radians) of the middle of the touched stretch of the disc.
  std::optional<double> bump_bearing;

  // Returns how far the disc can drive straight along `relative_angle` (robot
  // frame) before touching an obstacle, up to `max_distance` metres.
  double FreeDistance(double relative_angle, double max_distance = 6.0) const;
};

class Controller {
 public:
  virtual ~Controller() = default;
  // Returns the velocity this controller wants now (the filter makes it safe).
  virtual Velocity Command(const ControlContext& context) = 0;
  // Returns true once the controller has nothing left to do (the robot then stops).
  virtual bool Finished() const { return false; }
  // Returns a short description for log comments.
  virtual std::string Describe() const = 0;
};

}  // namespace amloc

#endif  // AMLOC_ENGINE_CONTROL_CONTROLLER_H_
