#include "engine/app/scan_assembler.h"

#include <cmath>

namespace amloc {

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
    if (kind_ != SensorKind::kLaser) {
      ++ignored_other_kind_;
      return std::nullopt;
    }
    ScanEvent event;
    event.timestamp = laser->timestamp;
    event.odom = laser->laser_odom;
    event.sensor_mount = Relative(laser->robot_odom, laser->laser_odom);
    event.ranges = laser->ranges;
    event.source = *laser;
    return Start(std::move(event));
  }
  if (const auto* sonar = std::get_if<SonarRecord>(&record)) {
    if (kind_ != SensorKind::kSonar) {
      ++ignored_other_kind_;
      return std::nullopt;
    }
    ScanEvent event;
    event.timestamp = sonar->timestamp;
    event.odom = last_odom_;
    event.ranges = sonar->ranges;
    event.source = *sonar;
    return Start(std::move(event));
  }
  return std::nullopt;
}

std::optional<ScanEvent> ScanAssembler::Finish() {
  std::optional<ScanEvent> done = std::move(pending_);
  pending_.reset();
  return done;
}

}  // namespace amloc
