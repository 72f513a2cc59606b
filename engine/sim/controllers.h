// How the simulated robot decides its velocities: scripted controllers (a list
// of waypoints, random wandering, wall following — the paper's passive
// baselines), remote commands (go to a point relative to the robot, set
// velocities), and the velocity filter that keeps every one of them off the
// walls. The Controller interface itself is engine/control/controller.h.
#ifndef AMLOC_ENGINE_SIM_CONTROLLERS_H_
#define AMLOC_ENGINE_SIM_CONTROLLERS_H_

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "engine/common/pose.h"
#include "engine/control/controller.h"
#include "engine/sim/sim_random.h"

namespace amloc {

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
