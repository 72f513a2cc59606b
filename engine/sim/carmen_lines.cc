#include "engine/sim/carmen_lines.h"

#include <cstdio>

namespace amloc {
namespace {

void Append(std::string& out, const char* format, double value) {
  char buffer[40];
  std::snprintf(buffer, sizeof(buffer), format, value);
  out += buffer;
}

void AppendPose(std::string& out, const Pose2& p) {
  Append(out, " %.5f", p.x);
  Append(out, " %.5f", p.y);
  Append(out, " %.6f", p.theta);
}

void AppendStamp(std::string& out, double timestamp, const std::string& host) {
  Append(out, " %.6f", timestamp);
  out += " " + host;
  Append(out, " %.6f", timestamp);
}

}  // namespace

std::string FormatOdomLine(const Pose2& odom, double tv, double rv, double timestamp,
                           const std::string& host) {
  std::string out = "ODOM";
  AppendPose(out, odom);
  Append(out, " %.5f", tv);
  Append(out, " %.5f", rv);
  out += " 0";
  AppendStamp(out, timestamp, host);
  return out;
}

std::string FormatSonarLine(double cone_angle, const std::vector<double>& ranges,
                            const std::vector<Pose2>& mounts, double timestamp,
                            const std::string& host) {
  std::string out = "SONAR";
  Append(out, " %.6f", cone_angle);
  out += " " + std::to_string(ranges.size());
  for (double r : ranges) Append(out, " %.4f", r);
  // Mounts round-trip exactly, so sensors that differ only by a whole number of
  // angle bins are recognised as such (and share one expected-range table).
  for (const Pose2& m : mounts) {
    Append(out, " %.17g", m.x);
    Append(out, " %.17g", m.y);
    Append(out, " %.17g", m.theta);
  }
  AppendStamp(out, timestamp, host);
  return out;
}

std::string FormatFlaserLine(const std::vector<double>& ranges, const Pose2& laser_odom,
                             const Pose2& robot_odom, double timestamp, const std::string& host) {
  std::string out = "FLASER " + std::to_string(ranges.size());
  for (double r : ranges) Append(out, " %.3f", r);
  AppendPose(out, laser_odom);
  AppendPose(out, robot_odom);
  AppendStamp(out, timestamp, host);
  return out;
}

std::string FormatTruePosLine(const Pose2& truth, const Pose2& odom, double timestamp,
                              const std::string& host) {
  std::string out = "TRUEPOS";
  AppendPose(out, truth);
  AppendPose(out, odom);
  AppendStamp(out, timestamp, host);
  return out;
}

std::string FormatParamLine(const std::string& name, const std::string& value) {
  return "PARAM " + name + " " + value;
}

std::string FormatParamNumber(double value) {
  char buffer[32];
  std::snprintf(buffer, sizeof(buffer), "%.6g", value);
  return buffer;
}

}  // namespace amloc
