#include "engine/nav/dynamic_window.h"

#include <algorithm>
#include <cmath>

namespace amloc {
namespace {

// Returns the pose after driving (v, w) for `t` seconds from the origin facing +x.
Pose2 ArcPose(double v, double w, double t) {
  if (std::fabs(w) < 1e-9) return {v * t, 0, 0};
  const double theta = w * t;
  const double r = v / w;
  return {r * std::sin(theta), r * (1 - std::cos(theta)), theta};
}

// Returns the values lo … hi in `n` even steps (lo alone when n < 2 or lo = hi).
std::vector<double> Samples(double lo, double hi, int n) {
  if (n < 2 || hi <= lo) return {lo};
  std::vector<double> values(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) values[static_cast<std::size_t>(i)] = lo + (hi - lo) * i / (n - 1);
  return values;
}

// Returns the bearing nearest `preferred` (in steps of 5° either way) along
// which the disc could drive straight on for at least `room` metres, or
// `preferred` when there is none.
double EscapeBearing(const std::vector<ObstaclePoint>& obstacles, double preferred, double radius,
                     double body, double room) {
  const double step = kPi / 36;
  for (int k = 0; k <= 36; ++k) {
    for (int side : {1, -1}) {
      const double bearing = WrapAngle(preferred + side * k * step);
      const double c = std::cos(bearing), s = std::sin(bearing);
      double distance = kNoObstacle;
      for (const ObstaclePoint& p : obstacles) {
        // The point in the frame of the robot turned to `bearing`.
        const ObstaclePoint turned{c * p.x + s * p.y, -s * p.x + c * p.y};
        distance = std::min(distance, ArcDistanceToPoint(1.0, 0.0, radius, turned, body));
      }
      if (distance >= room) return bearing;
      if (k == 0) break;
    }
  }
  return preferred;
}

}  // namespace

double ArcDistanceToPoint(double v, double w, double radius, const ObstaclePoint& point,
                          double body) {
  double px = point.x, py = point.y;
  if (v <= 0) return kNoObstacle;
  if (body < 0) body = radius;
  const bool straight = std::fabs(w) < 1e-9 || std::fabs(v / w) > 1e6;
  if (w < 0) py = -py;  // mirror a right turn into a left one
  const double r = straight ? 0 : v / std::fabs(w);
  // The centre of the turn is (0, r); the robot's centre at turn angle φ is
  // (r sin φ, r − r cos φ), the point's turn angle is φ_p, its distance from the centre dc.
  const double dc = std::hypot(px, py - r);
  // A point already nearer than `radius` blocks only motion that brings it within
  // `body`: every arc starts along +x, so it nears a point ahead, at most to the
  // closest approach of the line or circle it drives.
  if (std::hypot(px, py) <= radius) {
    if (px <= 0) return kNoObstacle;
    const double closest = straight ? std::fabs(py) : std::fabs(dc - r);
    return closest < body ? 0.0 : kNoObstacle;
  }
  if (straight) {
    if (px <= 0 || std::fabs(py) > radius) return kNoObstacle;
    return px - std::sqrt(radius * radius - py * py);
  }
  if (std::fabs(dc - r) > radius) return kNoObstacle;
  const double phi_p = std::atan2(px, r - py);
  const double c0 = (r * r + dc * dc - radius * radius) / (2 * r * dc);
  const double half = std::acos(std::clamp(c0, -1.0, 1.0));
  return r * WrapAngleTwoPi(phi_p - half);
}

double ArcDistanceToObstacles(double v, double w, double radius,
                              const std::vector<ObstaclePoint>& points, double body) {
  double best = kNoObstacle;
  for (const ObstaclePoint& p : points) {
    best = std::min(best, ArcDistanceToPoint(v, w, radius, p, body));
  }
  return best;
}

bool AdmissibleSpeed(double v, double distance, double brake) {
  if (v <= 0) return true;
  return v * v <= 2 * distance * brake;
}

DynamicWindowChoice ChooseDynamicWindowVelocity(const Velocity& current,
                                                const std::vector<ObstaclePoint>& obstacles,
                                                const ObstaclePoint& target, double speed_cap,
                                                const RobotSpec& robot,
                                                const DynamicWindowParams& params) {
  const double dt = params.step_s;
  const double v_cap = std::clamp(speed_cap, 0.0, robot.max_speed);
  const double v_lo = std::max(0.0, current.v - robot.max_accel * dt);
  const double v_hi = std::max(v_lo, std::min(v_cap, current.v + robot.max_accel * dt));
  const double w_now = std::clamp(current.w, -robot.max_turn_rate, robot.max_turn_rate);
  const double w_lo = std::max(-robot.max_turn_rate, w_now - robot.max_turn_accel * dt);
  const double w_hi = std::min(robot.max_turn_rate, w_now + robot.max_turn_accel * dt);
  const double radius = robot.radius + params.safety_margin;
  // Obstacles beyond what the window's top speed drives in clearance_horizon_s do
  // not tell its arcs apart: a crawling robot would otherwise prefer tight circles
  // that meet nothing to the straight arc toward a wall far ahead, and never speed up.
  const double clearance_cap =
      std::clamp(v_hi * params.clearance_horizon_s, params.clearance_floor, params.clearance_cap);

  double standing_room = kNoObstacle;
  for (const ObstaclePoint& p : obstacles) {
    standing_room = std::min(standing_room, std::max(0.0, std::hypot(p.x, p.y) - radius));
  }
  // The admissible pairs and their arc distances, which do not depend on the aim.
  struct Candidate {
    double v = 0;
    double w = 0;
    double distance = 0;
  };
  const double body = robot.radius + params.inner_margin;
  std::vector<Candidate> candidates;
  bool drives = false;  // some admissible pair drives at least safety_margin
  for (double v : Samples(v_lo, v_hi, params.speed_samples)) {
    for (double w : Samples(w_lo, w_hi, params.turn_samples)) {
      const double distance = ArcDistanceToObstacles(v, w, radius, obstacles, body);
      if (!AdmissibleSpeed(v, distance, robot.max_accel)) continue;
      candidates.push_back({v, w, distance});
      drives = drives || (v > 0 && distance >= params.safety_margin);
    }
  }
  auto choose = [&](const ObstaclePoint& aim) {
    DynamicWindowChoice choice;
    choice.velocity = {v_lo, w_now};
    choice.admissible = static_cast<int>(candidates.size());
    double best = -std::numeric_limits<double>::infinity();
    for (const Candidate& c : candidates) {
      const Pose2 ahead = ArcPose(c.v, c.w, params.heading_lookahead_s);
      const double bearing = WrapAngle(std::atan2(aim.y - ahead.y, aim.x - ahead.x) - ahead.theta);
      const double heading = 1 - std::fabs(bearing) / kPi;
      // Turning in place drives no arc: its clearance is the room around the robot.
      const double room = c.v > 0 ? c.distance : standing_room;
      const double clearance = std::min(room, clearance_cap) / clearance_cap;
      const double speed = robot.max_speed > 0 ? c.v / robot.max_speed : 0;
      const double score = params.heading_weight * heading + params.clearance_weight * clearance +
                           params.speed_weight * speed;
      if (score > best) {
        best = score;
        choice.velocity = {c.v, c.w};
        choice.found = true;
      }
    }
    return choice;
  };
  const DynamicWindowChoice choice = choose(target);
  if (drives || v_hi <= 0 || !choice.found) return choice;
  // Wedged: the window could drive, but every arc soon nears a point the robot
  // is already beside, so it would only ever turn back to face the target. Turn
  // instead toward the nearest heading it can drive off along.
  const double to_target = std::atan2(target.y, target.x);
  const double escape = EscapeBearing(obstacles, to_target, radius, body, params.safety_margin);
  if (escape == to_target) return choice;
  const double reach = std::hypot(target.x, target.y);
  return choose({reach * std::cos(escape), reach * std::sin(escape)});
}

}  // namespace amloc
