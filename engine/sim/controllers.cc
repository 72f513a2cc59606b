#include "engine/sim/controllers.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

namespace amloc {
namespace {

// Returns the velocity that steers from `pose` towards the point (gx, gy).
Velocity SteerTo(const Pose2& pose, double gx, double gy, const GoalParams& params,
                 const RobotSpec& robot) {
  const double distance = std::hypot(gx - pose.x, gy - pose.y);
  const double error = WrapAngle(std::atan2(gy - pose.y, gx - pose.x) - pose.theta);
  Velocity out;
  out.w = std::clamp(params.heading_gain * error, -robot.max_turn_rate, robot.max_turn_rate);
  if (std::fabs(error) < params.turn_in_place_above) {
    const double c = std::cos(error);
    out.v = robot.max_speed * c * c * std::min(1.0, distance / params.slow_down_distance);
  }
  return out;
}

class WaypointController : public Controller {
 public:
  WaypointController(std::vector<Pose2> points, bool loop, GoalParams params)
      : points_(std::move(points)), loop_(loop), params_(params) {}

  Velocity Command(const ControlContext& c) override {
    while (next_ < points_.size() &&
           PositionDistance(c.truth, points_[next_]) < params_.reach_distance) {
      ++next_;
      if (next_ == points_.size() && loop_) next_ = 0;
    }
    if (next_ >= points_.size()) return {};
    return SteerTo(c.truth, points_[next_].x, points_[next_].y, params_, *c.robot);
  }
  bool Finished() const override { return next_ >= points_.size(); }
  std::string Describe() const override {
    return "waypoints (" + std::to_string(points_.size()) +
           (loop_ ? " points, looping)" : " points)");
  }

 private:
  std::vector<Pose2> points_;
  bool loop_;
  GoalParams params_;
  std::size_t next_ = 0;
};

class GoToController : public Controller {
 public:
  GoToController(Pose2 target, GoalParams params) : target_(target), params_(params) {}

  Velocity Command(const ControlContext& c) override {
    if (done_ || PositionDistance(c.odom, target_) < params_.reach_distance) {
      done_ = true;
      return {};
    }
    return SteerTo(c.odom, target_.x, target_.y, params_, *c.robot);
  }
  bool Finished() const override { return done_; }
  std::string Describe() const override { return "goto"; }

 private:
  Pose2 target_;
  GoalParams params_;
  bool done_ = false;
};

class WanderController : public Controller {
 public:
  WanderController(std::uint64_t seed, WanderParams params) : rng_(seed), params_(params) {}

  Velocity Command(const ControlContext& c) override {
    const RobotSpec& robot = *c.robot;
    if (!started_) {
      heading_ = c.truth.theta;
      next_change_ = c.time + NextInterval();
      started_ = true;
    }
    if (c.time >= next_change_) {
      heading_ = WrapAngle(heading_ + rng_.Gaussian(params_.heading_sigma));
      next_change_ = c.time + NextInterval();
    }
    const double error = WrapAngle(heading_ - c.truth.theta);
    const double ahead = c.FreeDistance(error, 6.0);
    if (ahead < params_.min_free_ahead) {
      // Pick a random direction among those with room, else the roomiest.
      constexpr int kDirections = 16;
      std::vector<double> roomy;
      double best = -1, best_angle = 0;
      for (int i = 0; i < kDirections; ++i) {
        const double rel = -kPi + kTwoPi * i / kDirections;
        const double free = c.FreeDistance(rel, 6.0);
        if (free > 2.0 * params_.min_free_ahead) roomy.push_back(rel);
        if (free > best) best = free, best_angle = rel;
      }
      const double rel = roomy.empty() ? best_angle : roomy[rng_.UniformInt(roomy.size())];
      heading_ = WrapAngle(c.truth.theta + rel);
      next_change_ = c.time + NextInterval();
    }
    const double e = WrapAngle(heading_ - c.truth.theta);
    Velocity out;
    out.w = std::clamp(2.0 * e, -robot.max_turn_rate, robot.max_turn_rate);
    if (std::fabs(e) < DegreesToRadians(40)) {
      out.v = robot.max_speed * std::min(1.0, c.FreeDistance(0, 6.0) / 2.0);
    }
    return out;
  }
  std::string Describe() const override { return "wander"; }

 private:
  double NextInterval() { return params_.mean_turn_interval_s * rng_.Uniform(0.5, 1.5); }

  SimRandom rng_;
  WanderParams params_;
  bool started_ = false;
  double heading_ = 0;
  double next_change_ = 0;
};

class WallFollowController : public Controller {
 public:
  explicit WallFollowController(WallFollowParams params) : params_(params) {}

  Velocity Command(const ControlContext& c) override {
    const RobotSpec& robot = *c.robot;
    const double side_sign = params_.right_hand ? -1.0 : 1.0;  // side of the wall
    double side = std::numeric_limits<double>::infinity();
    for (double deg : {60.0, 75.0, 90.0, 105.0, 120.0}) {
      side = std::min(side, c.FreeDistance(side_sign * DegreesToRadians(deg), 4.0));
    }
    double front = std::numeric_limits<double>::infinity();
    for (double deg : {-25.0, -12.5, 0.0, 12.5, 25.0}) {
      front = std::min(front, c.FreeDistance(DegreesToRadians(deg), 4.0));
    }
    Velocity out;
    if (front < params_.distance + 0.3) {  // wall ahead: turn away from the followed side
      out.v = 0.1 * robot.max_speed;
      out.w = -side_sign * 0.6 * robot.max_turn_rate;
    } else if (side > 2.5 * params_.distance + 1.0) {  // lost the wall: curve towards its side
      out.v = 0.6 * robot.max_speed;
      out.w = side_sign * 0.5;
    } else {
      out.v = 0.7 * robot.max_speed;
      out.w = std::clamp(side_sign * params_.gain * (side - params_.distance), -0.8, 0.8);
    }
    return out;
  }
  std::string Describe() const override {
    return params_.right_hand ? "wall-follow (right)" : "wall-follow (left)";
  }

 private:
  WallFollowParams params_;
};

class VelocityController : public Controller {
 public:
  explicit VelocityController(Velocity velocity) : velocity_(velocity) {}
  Velocity Command(const ControlContext&) override { return velocity_; }
  std::string Describe() const override { return "velocity"; }

 private:
  Velocity velocity_;
};

}  // namespace

std::unique_ptr<Controller> MakeWaypointController(std::vector<Pose2> points, bool loop,
                                                   GoalParams params) {
  return std::make_unique<WaypointController>(std::move(points), loop, params);
}

std::unique_ptr<Controller> MakeGoToController(Pose2 target_odom, GoalParams params) {
  return std::make_unique<GoToController>(target_odom, params);
}

std::unique_ptr<Controller> MakeWanderController(std::uint64_t seed, WanderParams params) {
  return std::make_unique<WanderController>(seed, params);
}

std::unique_ptr<Controller> MakeWallFollowController(WallFollowParams params) {
  return std::make_unique<WallFollowController>(params);
}

std::unique_ptr<Controller> MakeVelocityController(Velocity velocity) {
  return std::make_unique<VelocityController>(velocity);
}

Velocity SafeVelocity(const Velocity& desired, const ControlContext& c) {
  const RobotSpec& robot = *c.robot;
  const ClearanceMap& map = *c.clearance;
  const double now = map.At(c.truth.x, c.truth.y);
  const double wanted = robot.radius + robot.safety_margin;
  const double required = std::min(wanted, now);  // never closer than now, when already close
  const auto admissible = [&](double v, double w) {
    if (v <= 0) return true;  // turning in place keeps the disc where it is
    const double horizon = v / robot.max_accel + 0.6;
    constexpr double kStep = 0.05;
    for (double t = kStep; t <= horizon + 1e-9; t += kStep) {
      const Pose2 p = DriveArc(c.truth, v, w, t);
      const double room = map.At(p.x, p.y);
      if (room < robot.radius || room < required - 1e-9) return false;
    }
    return true;
  };
  Velocity target{std::clamp(desired.v, 0.0, robot.max_speed),
                  std::clamp(desired.w, -robot.max_turn_rate, robot.max_turn_rate)};
  if (admissible(target.v, target.w)) return target;
  Velocity best{0, target.w};
  double best_cost = std::numeric_limits<double>::infinity();
  constexpr int kSpeeds = 8, kTurns = 8;
  for (int i = 0; i <= kSpeeds; ++i) {
    const double v = robot.max_speed * i / kSpeeds;
    for (int j = -kTurns; j <= kTurns; ++j) {
      const double w = robot.max_turn_rate * j / kTurns;
      const double dv = (v - target.v) / robot.max_speed;
      const double dw = (w - target.w) / robot.max_turn_rate;
      const double cost = dv * dv + 0.5 * dw * dw;
      if (cost < best_cost && admissible(v, w)) {
        best_cost = cost;
        best = {v, w};
      }
    }
  }
  return best;
}

}  // namespace amloc
