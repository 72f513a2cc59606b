// The dynamic window approach to collision avoidance (Fox, Burgard & Thrun 1997),
// the reactive local controller of active navigation. The robot drives circular
// arcs (v, ω). Each control step the search space is
//   * the dynamic window: the velocities reachable from the current one within
//     one step under the acceleration limits, clipped to the velocity limits;
//   * of those, the admissible ones: v ≤ √(2 · dist(v, ω) · brake), brake the
//     robot's max_accel and dist(v, ω) the arc length the disc (radius plus
//     safety_margin) drives along (v, ω) before it touches an obstacle point:
//     the robot can still stop in front of it;
// and the chosen pair maximises
//   G(v, ω) = heading_weight · heading + clearance_weight · clearance + speed_weight · speed,
// heading = 1 − |angle to the target from the pose after heading_lookahead_s| / π,
// clearance = min(dist, cap) / cap (for v = 0, which drives no arc, dist is the
// room around the robot: otherwise standing would always look safest), where cap
// is the distance the window's top speed covers in clearance_horizon_s, between
// clearance_floor and clearance_cap, and speed = v / max_speed, each in [0, 1].
// A robot wedged beside an obstacle (the window could drive, but no admissible
// arc runs safety_margin before touching) judges the heading toward the nearest
// bearing it could drive straight off along instead of the target's: facing the
// target would only hold it there. Obstacles are points in the robot frame
// (x ahead, y left), e.g. the live sonar readings.
#ifndef AMLOC_ENGINE_NAV_DYNAMIC_WINDOW_H_
#define AMLOC_ENGINE_NAV_DYNAMIC_WINDOW_H_

#include <limits>
#include <vector>

#include "engine/control/controller.h"

namespace amloc {

// A point in the robot frame: x ahead, y to the left, metres.
struct ObstaclePoint {
  double x = 0;
  double y = 0;
};

struct DynamicWindowParams {
  double step_s = 0.05;         // the control step: the window is what one step can reach
  int speed_samples = 7;        // v values across the window
  int turn_samples = 15;        // ω values across the window
  double safety_margin = 0.05;  // metres added to the robot's radius for the collision test
  // Metres added for points already within the safety margin (beside a door jamb):
  // arcs that keep at least this are still allowed, so the robot can move on.
  double inner_margin = 0.02;
  double heading_weight = 2.0;    // the paper's α
  double clearance_weight = 0.2;  // β
  double speed_weight = 0.2;      // γ
  double clearance_cap = 2.0;     // metres: obstacles farther along the arc count as this far
  // Seconds at the window's top speed: obstacles farther along the arc count as
  // that far (at least clearance_floor metres, at most clearance_cap).
  double clearance_horizon_s = 4.0;
  double clearance_floor = 0.3;
  double heading_lookahead_s = 1.0;  // seconds driven along the arc before the heading is judged
};

inline constexpr double kNoObstacle = std::numeric_limits<double>::infinity();

// Returns the arc length the disc of `radius` drives from the origin (facing +x)
// along (v, ω) before it touches `point`, within one revolution; kNoObstacle when
// never (v = 0 never moves the disc). A point already within `radius` (the body
// plus its safety margin) gives 0 when the arc would bring it within `body` and
// kNoObstacle otherwise: a robot inside the margin, e.g. beside a door jamb, may
// move along or out of it but not into its body radius. `body` < 0 means `radius`.
double ArcDistanceToPoint(double v, double w, double radius, const ObstaclePoint& point,
                          double body = -1);

// Returns the smallest ArcDistanceToPoint over `points`.
double ArcDistanceToObstacles(double v, double w, double radius,
                              const std::vector<ObstaclePoint>& points, double body = -1);

// Returns whether a robot moving at `v` can stop within `distance` braking at `brake`:
// v ≤ √(2 · distance · brake).
bool AdmissibleSpeed(double v, double distance, double brake);

// The outcome of one control step.
struct DynamicWindowChoice {
  Velocity velocity;
  bool found = false;  // some pair was admissible; otherwise velocity is the hardest brake
  int admissible = 0;  // admissible pairs in the window
};

// Returns the best pair of the window around `current` for the target point
// (robot frame) among `obstacles`, with speeds capped at `speed_cap` (≤ the
// robot's own limit; e.g. to stop at a goal).
DynamicWindowChoice ChooseDynamicWindowVelocity(const Velocity& current,
                                                const std::vector<ObstaclePoint>& obstacles,
                                                const ObstaclePoint& target, double speed_cap,
                                                const RobotSpec& robot,
                                                const DynamicWindowParams& params);

}  // namespace amloc

#endif  // AMLOC_ENGINE_NAV_DYNAMIC_WINDOW_H_
