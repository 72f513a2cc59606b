// CMU Wean Hall logs: `O x y θ ts` and `L x y θ xl yl θl r1..r180 ts`, with x,
// y and ranges in centimetres (converted to metres here) and angles in radians.
// The 180 beams run from right to left, 1° apart; 8191 cm (81.91 m) means no
// return and is kept as read.
#include <cstdint>
#include <string>
#include <utility>

#include "engine/common/pose.h"
#include "engine/log/field_reader.h"
#include "engine/log/log_parsers.h"

namespace amloc {
namespace {

using ParseResult = Result<std::optional<LogRecord>>;

constexpr double kCentimetresPerMetre = 100.0;
constexpr int kWeanBeams = 180;

// Returns `pose` with x and y converted from centimetres to metres.
Pose2 CentimetresToMetres(Pose2 pose) {
  pose.x /= kCentimetresPerMetre;
  pose.y /= kCentimetresPerMetre;
  return pose;
}

// O x y theta ts
ParseResult ParseWeanOdometry(FieldReader& reader) {
  OdometryRecord record;
  record.odom = CentimetresToMetres(reader.FinitePose(""));
  record.timestamp = reader.FiniteNumber("ts");
  reader.ExpectEnd();
  if (reader.failed()) return reader.error();
  return std::optional<LogRecord>(LogRecord(std::move(record)));
}

// L x y theta xl yl thetal r1..r180 ts
ParseResult ParseWeanLaser(FieldReader& reader) {
  LaserRecord record;
  record.robot_odom = CentimetresToMetres(reader.FinitePose(""));
  Pose2 laser;
  laser.x = reader.FiniteNumber("xl");
  laser.y = reader.FiniteNumber("yl");
  laser.theta = reader.FiniteNumber("thetal");
  record.laser_odom = CentimetresToMetres(laser);
  record.ranges.reserve(kWeanBeams);
  for (int k = 0; k < kWeanBeams && !reader.failed(); ++k) {
    record.ranges.push_back(reader.Number(FieldName("r", k + 1)) / kCentimetresPerMetre);
  }
  record.start_angle = -kPi / 2;
  record.angular_resolution = kPi / kWeanBeams;
  record.max_range = 0;  // not stated by the format
  record.timestamp = reader.FiniteNumber("ts");
  reader.ExpectEnd();
  if (reader.failed()) return reader.error();
  return std::optional<LogRecord>(LogRecord(std::move(record)));
}

}  // namespace

Result<std::optional<LogRecord>> ParseWeanFields(const std::vector<std::string_view>& fields,
                                                 const std::string& source_name, int line_number,
                                                 LogStats& stats) {
  FieldReader reader(fields, source_name, line_number);
  if (fields[0] == "O") return ParseWeanOdometry(reader);
  if (fields[0] == "L") return ParseWeanLaser(reader);
  ++stats.skipped_by_type[std::string(fields[0])];
  return std::optional<LogRecord>();
}

}  // namespace amloc
