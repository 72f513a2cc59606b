#include "tests/log/log_test_helpers.h"

#include <sstream>

namespace amloc::test {

void CheckPose(const Pose2& pose, double x, double y, double theta) {
  CHECK(pose.x == Approx(x));
  CHECK(pose.y == Approx(y));
  CHECK(pose.theta == Approx(theta));
}

void CheckCounts(const LogStats& stats, std::int64_t lines, std::int64_t records,
                 std::int64_t malformed) {
  CHECK(stats.lines == lines);
  CHECK(stats.records == records);
  CHECK(stats.malformed == malformed);
}

std::vector<std::string> SourceLines(const std::string& path) {
  auto source = OpenLineSource(path);
  REQUIRE(source.ok());
  std::vector<std::string> lines;
  while (auto line = source.value()->NextLine()) lines.push_back(*line);
  return lines;
}

std::vector<Item> ReadAll(const std::string& path, LogFormat format, LogStats* stats) {
  auto reader = LogReader::Open(path, format);
  REQUIRE(reader.ok());
  std::vector<Item> items;
  for (int guard = 0; guard < 1000000; ++guard) {
    auto next = reader.value()->Next();
    if (!next.ok()) {
      items.push_back({std::nullopt, next.error()});
      continue;
    }
    if (!next.value()) break;
    items.push_back({*next.value(), std::nullopt});
  }
  if (stats != nullptr) *stats = reader.value()->stats();
  return items;
}

std::string Describe(const LogRecord& record) {
  std::ostringstream out;
  out.precision(17);
  const auto pose = [&out](const Pose2& p) { out << p.x << ' ' << p.y << ' ' << p.theta << ' '; };
  if (const auto* o = std::get_if<OdometryRecord>(&record)) {
    out << "O ";
    pose(o->odom);
    out << o->translational_velocity << ' ' << o->rotational_velocity << ' ' << o->timestamp;
  } else if (const auto* l = std::get_if<LaserRecord>(&record)) {
    out << "L " << l->start_angle << ' ' << l->angular_resolution << ' ' << l->max_range << ' ';
    for (double r : l->ranges) out << r << ' ';
    pose(l->laser_odom);
    pose(l->robot_odom);
    out << l->timestamp;
  } else if (const auto* s = std::get_if<SonarRecord>(&record)) {
    out << "S " << s->cone_angle << ' ';
    for (double r : s->ranges) out << r << ' ';
    for (const auto& p : s->sensor_poses) pose(p);
    out << s->timestamp;
  } else if (const auto* t = std::get_if<TruePoseRecord>(&record)) {
    out << "T ";
    pose(t->truth);
    pose(t->odom);
    out << t->timestamp;
  } else if (const auto* p = std::get_if<ParamRecord>(&record)) {
    out << "P " << p->name << ' ' << p->value;
  }
  return out.str();
}

Error ParseError(const std::string& line, LogFormat format) {
  LogStats stats;
  auto result = ParseLogLine(line, format, "test.log", 7, stats);
  INFO(line.substr(0, 80));
  REQUIRE_FALSE(result.ok());
  return result.error();
}

std::string Flaser(int n) {
  std::string line = "FLASER " + std::to_string(n);
  for (int i = 0; i < n; ++i) line += " 1.5";
  return line + " 1 2 0.5 3 4 0.25 12.5 host 12.6";
}

std::string WeanLaser(int n) {
  std::string line = "L 100 200 0.5 125 200 0.5";
  for (int i = 0; i < n; ++i) line += " 100";
  return line + " 3.25";
}

}  // namespace amloc::test
