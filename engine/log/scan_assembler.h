// Turns a stream of log records into the scans the filter consumes: each range
// message with the odometry at its time and, when the log has it, the reference
// pose (a TRUEPOS line that follows it).
#ifndef AMLOC_ENGINE_LOG_SCAN_ASSEMBLER_H_
#define AMLOC_ENGINE_LOG_SCAN_ASSEMBLER_H_

#include <optional>
#include <variant>
#include <vector>

#include "engine/common/pose.h"
#include "engine/log/log_record.h"
#include "engine/log/sensor_kind.h"

namespace amloc {

struct ScanEvent {
  double timestamp = 0;
  // Odometry pose of the frame the filter tracks: the laser for a laser scan (its
  // beams then all start at the origin), the robot for sonar.
  Pose2 odom;
  // The tracked frame in the robot frame (identity for sonar).
  Pose2 sensor_mount;
  std::vector<double> ranges;  // every beam of the message, as read
  std::variant<std::monostate, LaserRecord, SonarRecord> source;  // the message itself
  std::optional<Pose2> truth;  // reference robot pose in the world
};

class ScanAssembler {
 public:
  // Collects scans of `kind`; range messages of the other kind are ignored.
  explicit ScanAssembler(SensorKind kind) : kind_(kind) {}

  // Feeds one record; returns the previous scan once it is complete (a new range
  // message arrived, so no TRUEPOS can still belong to it).
  std::optional<ScanEvent> Add(const LogRecord& record);
  // Returns the last pending scan at the end of the log.
  std::optional<ScanEvent> Finish();
  // Number of range messages of the other sensor kind that were ignored.
  int ignored_other_kind() const { return ignored_other_kind_; }

 private:
  std::optional<ScanEvent> Start(ScanEvent next);
  // Returns whether scans of `kind` are assembled; counts the other kind's as ignored.
  bool Reads(SensorKind kind);

  SensorKind kind_;
  std::optional<ScanEvent> pending_;
  Pose2 last_odom_;
  int ignored_other_kind_ = 0;
};

}  // namespace amloc

#endif  // AMLOC_ENGINE_LOG_SCAN_ASSEMBLER_H_
