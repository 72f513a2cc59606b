#include "engine/log/scan_assembler.h"

#include <cmath>

namespace amloc {
namespace {

// Returns the scan of a laser message: it carries its own odometry.
ScanEvent LaserScan(const LaserRecord& laser) {
  ScanEvent event;
  event.timestamp = laser.timestamp;
  event.odom = laser.laser_odom;
  event.sensor_mount = Relative(laser.robot_odom, laser.laser_odom);
  event.ranges = laser.ranges;
  event.source = laser;
  return event;
}

// Returns the scan of a sonar message, taken at the last odometry pose `odom`.
ScanEvent SonarScan(const SonarRecord& sonar, const Pose2& odom) {
  ScanEvent event;
  event.timestamp = sonar.timestamp;
  event.odom = odom;
  event.ranges = sonar.ranges;
  event.source = sonar;
  return event;
}

}  // namespace

bool ScanAssembler::Reads(SensorKind kind) {
  if (kind == kind_) return true;
  ++ignored_other_kind_;
  return false;
}

std::optional<ScanEvent> ScanAssembler::Start(ScanEvent next) {
  std::optional<ScanEvent> done = std::move(pending_);
  pending_ = std::move(next);
  return done;
}

std::optional<ScanEvent> ScanAssembler::Add(const LogRecord& record) {
  if (const auto* odom = std::get_if<OdometryRecord>(&record)) {
    last_odom_ = odom->odom;
    return std::nullopt;
  }
  if (const auto* truth = std::get_if<TruePoseRecord>(&record)) {
    if (pending_ && !pending_->truth) pending_->truth = truth->truth;
    return std::nullopt;
  }
  if (const auto* laser = std::get_if<LaserRecord>(&record)) {
    return Reads(SensorKind::kLaser) ? Start(LaserScan(*laser)) : std::nullopt;
  }
  if (const auto* sonar = std::get_if<SonarRecord>(&record)) {
    return Reads(SensorKind::kSonar) ? Start(SonarScan(*sonar, last_odom_)) : std::nullopt;
  }
  return std::nullopt;
}

std::optional<ScanEvent> ScanAssembler::Finish() {
  std::optional<ScanEvent> done = std::move(pending_);
  pending_.reset();
  return done;
}

}  // namespace amloc
