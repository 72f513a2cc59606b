// CARMEN text logs: `NAME fields… ipc_timestamp host logger_timestamp`, metres
// and radians. Pose fields, sensor geometry and timestamps must be finite numbers;
// range and velocity values are kept as read (NaN, inf, negative and huge
// included). A line that ends right after its numeric fields gets timestamp 0.
#include <cstdint>
#include <string>
#include <utility>

#include "engine/common/pose.h"
#include "engine/log/field_reader.h"
#include "engine/log/log_parsers.h"

namespace amloc {
namespace {

using ParseResult = Result<std::optional<LogRecord>>;

// Returns the record, or the reader's first error.
template <typename Record>
ParseResult Finish(const FieldReader& reader, Record record) {
  if (reader.failed()) return reader.error();
  return std::optional<LogRecord>(LogRecord(std::move(record)));
}

// Reads the line's closing `ipc_timestamp host logger_timestamp` into `record`,
// then returns it or the line's error.
template <typename Record>
ParseResult FinishWithTimestamp(FieldReader& reader, Record record) {
  record.timestamp = reader.CarmenTimestamp();
  return Finish(reader, std::move(record));
}

// Reads `n` range values named r1..rn.
std::vector<double> ReadRanges(FieldReader& reader, std::int64_t n) {
  std::vector<double> ranges;
  ranges.reserve(static_cast<std::size_t>(n));
  for (std::int64_t k = 0; k < n && !reader.failed(); ++k) {
    ranges.push_back(reader.Number(FieldName("r", k + 1)));
  }
  return ranges;
}

// ODOM x y theta tv rv accel
ParseResult ParseOdom(FieldReader& reader) {
  OdometryRecord record;
  record.odom = reader.FinitePose("");
  record.translational_velocity = reader.Number("tv");
  record.rotational_velocity = reader.Number("rv");
  reader.Number("accel");
  return FinishWithTimestamp(reader, std::move(record));
}

// FLASER n r1..rn x y theta odom_x odom_y odom_theta: 180° starting at −90°.
ParseResult ParseFlaser(FieldReader& reader) {
  LaserRecord record;
  const std::int64_t n = reader.Count("n", 1, 6);
  record.ranges = ReadRanges(reader, n);
  record.start_angle = -kPi / 2;
  record.angular_resolution = n > 0 ? kPi / static_cast<double>(n) : 0.0;
  record.laser_odom = reader.FinitePose("");
  record.robot_odom = reader.FinitePose("odom_");
  return FinishWithTimestamp(reader, std::move(record));
}

// ROBOTLASER1 type start_angle fov angular_res max_range accuracy remission_mode
// n r1..rn n_rem rem1..rem_nrem laser_x laser_y laser_theta robot_x robot_y
// robot_theta tv rv forward_safety side_safety turn_axis
ParseResult ParseRobotLaser(FieldReader& reader) {
  LaserRecord record;
  reader.Number("type");
  record.start_angle = reader.FiniteNumber("start_angle");
  reader.FiniteNumber("fov");
  record.angular_resolution = reader.FiniteNumber("angular_res");
  record.max_range = reader.FiniteNumber("max_range");
  reader.Number("accuracy");
  reader.Number("remission_mode");
  const std::int64_t n = reader.Count("n", 1, 12);
  record.ranges = ReadRanges(reader, n);
  const std::int64_t n_remission = reader.Count("n_rem", 1, 11);
  for (std::int64_t k = 0; k < n_remission && !reader.failed(); ++k) {
    reader.Number(FieldName("rem", k + 1));
  }
  record.laser_odom = reader.FinitePose("laser_");
  record.robot_odom = reader.FinitePose("robot_");
  reader.Number("tv");
  reader.Number("rv");
  reader.Number("forward_safety");
  reader.Number("side_safety");
  reader.Number("turn_axis");
  return FinishWithTimestamp(reader, std::move(record));
}

// SONAR cone_angle n r1..rn (x y theta)×n, poses in the robot frame.
ParseResult ParseSonar(FieldReader& reader) {
  SonarRecord record;
  record.cone_angle = reader.FiniteNumber("cone_angle");
  const std::int64_t n = reader.Count("n", 4, 0);
  record.ranges = ReadRanges(reader, n);
  record.sensor_poses.reserve(static_cast<std::size_t>(n));
  for (std::int64_t k = 0; k < n && !reader.failed(); ++k) {
    record.sensor_poses.push_back(reader.FinitePose("", k + 1));
  }
  return FinishWithTimestamp(reader, std::move(record));
}

// TRUEPOS true_x true_y true_theta odom_x odom_y odom_theta
ParseResult ParseTruePos(FieldReader& reader) {
  TruePoseRecord record;
  record.truth = reader.FinitePose("true_");
  record.odom = reader.FinitePose("odom_");
  return FinishWithTimestamp(reader, std::move(record));
}

// PARAM name value [host timestamp]
ParseResult ParseParam(FieldReader& reader) {
  ParamRecord record;
  record.name = std::string(reader.Text("name"));
  record.value = std::string(reader.Text("value"));
  return Finish(reader, std::move(record));
}

}  // namespace

Result<std::optional<LogRecord>> ParseCarmenFields(const std::vector<std::string_view>& fields,
                                                   const std::string& source_name, int line_number,
                                                   LogStats& stats) {
  FieldReader reader(fields, source_name, line_number);
  const std::string_view name = fields[0];
  if (name == "ODOM") return ParseOdom(reader);
  if (name == "FLASER") return ParseFlaser(reader);
  if (name == "ROBOTLASER1") return ParseRobotLaser(reader);
  if (name == "SONAR") return ParseSonar(reader);
  if (name == "TRUEPOS") return ParseTruePos(reader);
  if (name == "PARAM") return ParseParam(reader);
  // SYNC, RAWLASER1, RLASER (a rear laser, which LaserRecord cannot tell apart
  // from the front one), …: not read.
  ++stats.skipped_by_type[std::string(name)];
  return std::optional<LogRecord>();
}

}  // namespace amloc
