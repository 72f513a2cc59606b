#include "engine/sim/robot_simulator.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <optional>
#include <string>
#include <utility>

#include "engine/sim/carmen_lines.h"
#include "engine/sim/controllers.h"
#include "engine/sim/sim_log.h"

namespace amloc {
namespace {

// Returns "; the nearest point with room is X, Y" for a robot of `radius` near
// `p`, or nothing when the map has no such point.
std::string NearestRoomText(const ClearanceMap& clearance, const Pose2& p, double radius) {
  const std::optional<Pose2> room = clearance.NearestRoom(p.x, p.y, radius);
  if (!room) return "";
  return "; the nearest point with room is " + FormatParamNumber(room->x) + ", " +
         FormatParamNumber(room->y);
}

// Returns the bearing (robot frame) of the nearest obstacle point to the robot
// at `pose`, searched within `reach` metres (0 when none is that near).
double ContactBearing(const ClearanceMap& clearance, const Pose2& pose, double reach) {
  const std::optional<Pose2> nearest = clearance.NearestObstacle(pose.x, pose.y, reach);
  if (!nearest) return 0;
  return WrapAngle(std::atan2(nearest->y - pose.y, nearest->x - pose.x) - pose.theta);
}

std::int64_t StepsPer(double period, double step) {
  return static_cast<std::int64_t>(std::llround(period / step));
}

// Returns `range` as a robot's log reports it: printed with `format`, read back.
double Reported(double range, const char* format) {
  char buffer[32];
  std::snprintf(buffer, sizeof(buffer), format, range);
  return std::strtod(buffer, nullptr);
}

}  // namespace

RobotSimulator::RobotSimulator(std::shared_ptr<const OccupancyMap> map, const SimConfig& config)
    : config_(config),
      clearance_(std::move(map)),
      sonar_rig_(MakeSonarRing(config.sonar)),
      rng_(config.seed),
      truth_(config.start) {
  odom_every_ = StepsPer(config.odom_period_s, config.step_s);
  scan_every_ = StepsPer(config.scan_period_s, config.step_s);
  stats_.min_clearance_m = clearance_.At(truth_.x, truth_.y);
}

Result<std::unique_ptr<RobotSimulator>> RobotSimulator::Create(
    std::shared_ptr<const OccupancyMap> map, const SimConfig& config) {
  if (!(config.step_s > 0)) return MakeError("", 0, "step_s", "must be positive");
  for (const auto& [name, period] :
       {std::pair<const char*, double>{"odom_period_s", config.odom_period_s},
        {"scan_period_s", config.scan_period_s}}) {
    const double ratio = period / config.step_s;
    if (!(ratio >= 1) || std::fabs(ratio - std::round(ratio)) > 1e-6) {
      return MakeError(
          "", 0, name,
          "must be a positive multiple of the step (" + FormatParamNumber(config.step_s) + " s)");
    }
  }
  auto sim = std::unique_ptr<RobotSimulator>(new RobotSimulator(std::move(map), config));
  const Pose2& s = config.start;
  if (!sim->clearance_.Fits(s.x, s.y, config.robot.radius)) {
    return MakeError("", 0, "start",
                     "no room for the robot (radius " + FormatParamNumber(config.robot.radius) +
                         " m) at " + FormatParamNumber(s.x) + ", " + FormatParamNumber(s.y) +
                         " (clearance " + FormatParamNumber(sim->clearance_.At(s.x, s.y)) + " m)" +
                         NearestRoomText(sim->clearance_, s, config.robot.radius));
  }
  return sim;
}

void RobotSimulator::SetController(std::unique_ptr<Controller> controller) {
  controller_ = std::move(controller);
}

SimStep RobotSimulator::Step() {
  const double dt = config_.step_s;
  const RobotSpec& robot = config_.robot;
  ControlContext context{truth_, odom_, velocity_, time(), &clearance_, &robot, bump_bearing_};
  bump_bearing_.reset();
  Velocity desired = controller_ ? controller_->Command(context) : Velocity{};
  if (controller_ && controller_->Finished()) desired = {};
  const Velocity safe =
      velocity_filter_ ? SafeVelocity(desired, context)
                       : Velocity{std::clamp(desired.v, 0.0, robot.max_speed),
                                  std::clamp(desired.w, -robot.max_turn_rate, robot.max_turn_rate)};
  // Acceleration limits.
  Velocity next;
  next.v =
      velocity_.v + std::clamp(safe.v - velocity_.v, -robot.max_accel * dt, robot.max_accel * dt);
  next.w = velocity_.w +
           std::clamp(safe.w - velocity_.w, -robot.max_turn_accel * dt, robot.max_turn_accel * dt);
  // A braking robot that still faces the obstacle stops hard (the bumper).
  Pose2 moved = DriveArc(truth_, next.v, next.w, dt);
  if (!clearance_.Fits(moved.x, moved.y, robot.radius)) {
    ++stats_.emergency_stops;
    bump_bearing_ = ContactBearing(clearance_, truth_, robot.radius + 0.1);
    next.v = 0;
    moved = DriveArc(truth_, 0, next.w, dt);
  }
  // True increment in the robot frame: forward distance and rotation.
  const double c = std::cos(truth_.theta), s = std::sin(truth_.theta);
  const double dx = moved.x - truth_.x, dy = moved.y - truth_.y;
  const double trans = c * dx + s * dy;
  const double drift = -s * dx + c * dy;  // sideways (only from arc curvature)
  const double rot = WrapAngle(moved.theta - truth_.theta);
  truth_ = moved;
  velocity_ = next;
  stats_.distance_m += std::hypot(dx, dy);
  stats_.turned_rad += std::fabs(rot);
  stats_.min_clearance_m = std::min(stats_.min_clearance_m, clearance_.At(truth_.x, truth_.y));

  // Encoders: the same increment with random and systematic error.
  const OdometryError& e = config_.odometry;
  const double abs_trans = std::fabs(trans), abs_rot = std::fabs(rot);
  const double trans_noise = rng_.Gaussian(e.trans_sigma_per_sqrt_m * std::sqrt(abs_trans));
  const double rot_noise =
      rng_.Gaussian(std::sqrt(e.rot_sigma_per_sqrt_rad * e.rot_sigma_per_sqrt_rad * abs_rot +
                              e.rot_sigma_per_sqrt_m * e.rot_sigma_per_sqrt_m * abs_trans));
  const double o_trans = trans * (1 + e.trans_scale_bias) + trans_noise;
  const double o_rot = rot + rot_noise + e.rot_bias_per_m * abs_trans;
  // (trans, drift) is the displacement in the robot frame before the step.
  const double oc = std::cos(odom_.theta), os = std::sin(odom_.theta);
  const double o_drift = trans != 0 ? drift * o_trans / trans : 0.0;
  odom_ = {odom_.x + o_trans * oc - o_drift * os, odom_.y + o_trans * os + o_drift * oc,
           WrapAngle(odom_.theta + o_rot)};
  odom_velocity_ = {o_trans / dt, o_rot / dt};

  ++steps_;
  stats_.time_s = time();
  SimStep step;
  step.odometry_due = steps_ % odom_every_ == 0;
  if (steps_ % scan_every_ == 0) step.scan = Scan();
  step.time_s = time();
  step.truth = truth_;
  step.odom = odom_;
  step.odom_velocity = odom_velocity_;
  return step;
}

void RobotSimulator::Step(std::vector<std::string>& lines) {
  AppendSimLogLines(Step(), *this, lines);
}

SimScan RobotSimulator::Scan() {
  const OccupancyMap& map = clearance_.map();
  SimScan scan;
  if (config_.sensor == SensorKind::kSonar) {
    const std::size_t n = sonar_rig_.beams.size();
    scan.ranges.assign(n, -1.0);
    const double max_range = config_.sonar.max_range;
    for (std::size_t k = 0; k < n; ++k) {
      const BeamMount& beam = sonar_rig_.beams[k];
      const double truth_range =
          TrueSonarRange(map, SensorWorldPose(truth_, beam.mount), beam.cone_width, max_range);
      // Draw the noise of every sonar, read or not, so a seed gives the same world.
      const double reading = NoisyRange(truth_range, max_range, config_.sonar_noise, rng_);
      if (only_sonar_next_ < 0 || static_cast<std::size_t>(only_sonar_next_) == k)
        scan.ranges[k] = Reported(reading, "%.4f");
    }
    only_sonar_next_ = -1;
  } else {
    const SimLaserSpec& laser = config_.laser;
    const Pose2 laser_world = Compose(truth_, laser.mount);
    scan.ranges.resize(static_cast<std::size_t>(laser.beams));
    for (int i = 0; i < laser.beams; ++i) {
      Pose2 ray = laser_world;
      ray.theta = laser_world.theta - kPi / 2 + i * kPi / laser.beams;
      const double truth_range = TrueSonarRange(map, ray, 0.0, laser.max_range);
      scan.ranges[static_cast<std::size_t>(i)] =
          Reported(NoisyRange(truth_range, laser.max_range, config_.laser_noise, rng_), "%.3f");
    }
  }
  ++stats_.scans;
  return scan;
}

}  // namespace amloc
