#include "engine/nav/window_controller.h"

#include <algorithm>
#include <cmath>
#include <utility>

namespace amloc {
namespace {

// Returns the point (x, y) of the odometry frame in the frame of the robot at `odom`.
ObstaclePoint ToRobotFrame(const Pose2& odom, double x, double y) {
  const Pose2 p = Relative(odom, Pose2{x, y, 0});
  return {p.x, p.y};
}

class WindowPathController : public Controller {
 public:
  WindowPathController(std::vector<Pose2> waypoints, std::shared_ptr<SonarObstacleMemory> obstacles,
                       const WindowFollowerParams& params)
      : waypoints_(std::move(waypoints)), obstacles_(std::move(obstacles)), params_(params) {}

  Velocity Command(const ControlContext& context) override {
    const Pose2& p = context.odom;
    if (context.bump_bearing)
      obstacles_->AddContact(p, *context.bump_bearing, context.robot->radius);
    if (finished_ || waypoints_.empty() ||
        PositionDistance(p, waypoints_.back()) < params_.reach_distance) {
      finished_ = true;
      return {};
    }
    while (next_ + 1 < waypoints_.size() &&
           PositionDistance(p, waypoints_[next_]) < params_.look_ahead) {
      ++next_;
    }
    const Pose2& aim = waypoints_[next_];
    const RobotSpec& robot = *context.robot;
    // Stop at the goal: no faster than braking lets the robot halt within reach of it.
    const double to_goal =
        std::max(0.0, PositionDistance(p, waypoints_.back()) - 0.5 * params_.reach_distance);
    const double speed_cap = std::sqrt(2 * to_goal * robot.max_accel);
    const DynamicWindowChoice choice = ChooseDynamicWindowVelocity(
        context.current, obstacles_->InRobotFrame(p), ToRobotFrame(p, aim.x, aim.y), speed_cap,
        robot, params_.window);
    return choice.velocity;
  }
  bool Finished() const override { return finished_; }
  std::string Describe() const override { return "dynamic window path follower"; }

 private:
  std::vector<Pose2> waypoints_;
  std::shared_ptr<SonarObstacleMemory> obstacles_;
  WindowFollowerParams params_;
  std::size_t next_ = 0;
  bool finished_ = false;
};

}  // namespace

SonarObstacleMemory::SonarObstacleMemory(const SensorRig& rig, double max_range, int scans_kept,
                                         int points_per_reading, double confirm_radius)
    : beams_(rig.beams),
      max_range_(max_range),
      scans_kept_(std::max(1, scans_kept)),
      points_per_reading_(std::max(1, points_per_reading)),
      confirm_radius_(confirm_radius) {}

void SonarObstacleMemory::AddScan(const std::vector<double>& ranges, const Pose2& odom) {
  Scan scan;
  const std::size_t n = std::min(ranges.size(), beams_.size());
  const int m = points_per_reading_;
  for (std::size_t k = 0; k < n; ++k) {
    const double r = ranges[k];
    if (r < 0 || r >= max_range_ - 0.01) continue;
    const Pose2 sensor = Compose(odom, beams_[k].mount);
    scan.echoes.push_back({sensor, r, beams_[k].cone_width / 2});
    for (int j = 0; j < m; ++j) {
      const double a =
          m == 1 ? 0.0 : beams_[k].cone_width * (static_cast<double>(j) / (m - 1) - 0.5);
      const Pose2 hit = Compose(sensor, Pose2{r * std::cos(a), r * std::sin(a), 0});
      scan.points.push_back({hit.x, hit.y});
    }
  }
  scans_.push_back(std::move(scan));
  while (static_cast<int>(scans_.size()) > scans_kept_) scans_.pop_front();
  Carve();
  for (Contact& c : contacts_) --c.scans_left;
  contacts_.erase(std::remove_if(contacts_.begin(), contacts_.end(),
                                 [](const Contact& c) { return c.scans_left <= 0; }),
                  contacts_.end());
}

void SonarObstacleMemory::AddContact(const Pose2& odom, double bearing, double radius) {
  const Pose2 at = Compose(odom, Pose2{radius * std::cos(bearing), radius * std::sin(bearing), 0});
  contacts_.push_back({{at.x, at.y}, kContactScansKept});
}

void SonarObstacleMemory::Carve() {
  // The points no echo carves, each with its scan and reading.
  struct Survivor {
    ObstaclePoint point;
    std::size_t scan = 0;
    int reading = 0;
  };
  std::vector<Survivor> survivors;
  for (std::size_t s = 0; s < scans_.size(); ++s) {
    const Scan& scan = scans_[s];
    for (std::size_t q = 0; q < scan.points.size(); ++q) {
      const ObstaclePoint& p = scan.points[q];
      bool empty = false;
      for (const Scan& other : scans_) {
        for (const Echo& e : other.echoes) {
          const double dx = p.x - e.sensor.x, dy = p.y - e.sensor.y;
          if (std::hypot(dx, dy) >= e.range - kCarveRangeMargin) continue;
          const double off_axis = std::abs(WrapAngle(std::atan2(dy, dx) - e.sensor.theta));
          if (off_axis < e.half_cone - kCarveAngleMargin) {
            empty = true;
            break;
          }
        }
        if (empty) break;
      }
      if (!empty) survivors.push_back({p, s, static_cast<int>(q) / points_per_reading_});
    }
  }
  carved_.clear();
  const std::size_t newest = scans_.size() - 1;
  const double radius_squared = confirm_radius_ * confirm_radius_;
  for (const Survivor& p : survivors) {
    bool confirmed = confirm_radius_ <= 0 || p.scan == newest;
    for (std::size_t o = 0; o < survivors.size() && !confirmed; ++o) {
      const Survivor& other = survivors[o];
      if (other.scan == p.scan && other.reading == p.reading) continue;
      // Squared distances: this is the memory's inner loop, once per pair of points.
      const double dx = p.point.x - other.point.x, dy = p.point.y - other.point.y;
      confirmed = dx * dx + dy * dy < radius_squared;
    }
    if (confirmed) carved_.push_back(p.point);
  }
}

std::vector<ObstaclePoint> SonarObstacleMemory::InRobotFrame(const Pose2& odom) const {
  std::vector<ObstaclePoint> out;
  out.reserve(carved_.size() + contacts_.size());
  for (const ObstaclePoint& p : carved_) out.push_back(ToRobotFrame(odom, p.x, p.y));
  for (const Contact& c : contacts_) out.push_back(ToRobotFrame(odom, c.point.x, c.point.y));
  return out;
}

std::unique_ptr<Controller> MakeWindowPathController(std::vector<Pose2> waypoints,
                                                     std::shared_ptr<SonarObstacleMemory> obstacles,
                                                     const WindowFollowerParams& params) {
  return std::make_unique<WindowPathController>(std::move(waypoints), std::move(obstacles), params);
}

}  // namespace amloc
