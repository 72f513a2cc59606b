// How the simulated robot decides its velocities: scripted controllers (a list
// of waypoints, random wandering, wall following — the paper's passive
// baselines), remote commands (go to a point relative to the robot, set
// velocities), and the velocity filter that keeps every one of them off the walls.
#ifndef AMLOC_ENGINE_SIM_CONTROLLERS_H_
#define AMLOC_ENGINE_SIM_CONTROLLERS_H_

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "engine/common/pose.h"
#include "engine/sim/clearance_map.h"
#include "engine/sim/sim_random.h"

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

// Parameters of goal-seeking (waypoints and go-to).
struct GoalParams {
  double reach_distance = 0.2;                        // metres: a goal closer than this is reached
  double heading_gain = 1.5;                          // rad/s per rad of heading error
  double turn_in_place_above = DegreesToRadians(50);  // heading error beyond which v = 0
  double slow_down_distance = 0.8;                    // metres: speed falls linearly inside it
};

// Returns a controller that visits `points` (world x, y; theta ignored) in order,
// tracking the true pose; with `loop` it starts over after the last.
std::unique_ptr<Controller> MakeWaypointController(std::vector<Pose2> points, bool loop,
                                                   GoalParams params = {});

// Returns a controller that drives to `target` given in the odometry frame,
// tracking the odometry pose (what a remote `GOTO` does).
std::unique_ptr<Controller> MakeGoToController(Pose2 target_odom, GoalParams params = {});

// Parameters of random wandering.
struct WanderParams {
  double mean_turn_interval_s = 5.0;            // a new random heading about this often
  double heading_sigma = DegreesToRadians(60);  // spread of each new heading
  double min_free_ahead = 1.0;  // metres: closer obstacles ahead make it pick a free direction
};

// Returns a random-wandering controller drawing from its own generator seeded with `seed`.
std::unique_ptr<Controller> MakeWanderController(std::uint64_t seed, WanderParams params = {});

// Parameters of wall following.
struct WallFollowParams {
  double distance = 0.6;   // metres between the disc's edge and the wall
  bool right_hand = true;  // keep the wall on the right
  double gain = 1.5;       // rad/s per metre of distance error
};

// Returns a wall-following controller.
std::unique_ptr<Controller> MakeWallFollowController(WallFollowParams params = {});

// Returns a controller that holds `velocity` (a remote `VEL`; `STOP` is zero velocity).
std::unique_ptr<Controller> MakeVelocityController(Velocity velocity);

// Returns the velocity closest to `desired` (speed limits applied) whose arc,
// followed for the stopping time plus a margin, keeps the disc `safety_margin`
// away from obstacles (or at least no closer than it is now); turning in place
// is always allowed.
Velocity SafeVelocity(const Velocity& desired, const ControlContext& context);

}  // namespace amloc

#endif  // AMLOC_ENGINE_SIM_CONTROLLERS_H_
