#include "engine/log/log_reader.h"

#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include "tests/support/files.h"
#include "tests/support/intel.h"
#include "tests/support/temp_dir.h"

namespace amloc {
namespace {

using test::ReadBytes;
using test::TempDir;
using test::WriteBytes;
using test::WriteGzip;

const std::string kDataDir = std::string(AMLOC_TEST_DATA_DIR) + "/logs";

// Checks each component of `pose` against (x, y, theta), to float precision.
void CheckPose(const Pose2& pose, double x, double y, double theta) {
  CHECK(pose.x == Approx(x));
  CHECK(pose.y == Approx(y));
  CHECK(pose.theta == Approx(theta));
}

// Returns every line of `path` through OpenLineSource.
std::vector<std::string> ReadLines(const std::string& path) {
  auto source = OpenLineSource(path);
  REQUIRE(source.ok());
  std::vector<std::string> lines;
  while (auto line = source.value()->NextLine()) lines.push_back(*line);
  return lines;
}

// One result of LogReader::Next(): a record or an error.
struct Item {
  std::optional<LogRecord> record;
  std::optional<Error> error;
};

// Returns everything a reader of `path` yields, up to its end.
std::vector<Item> ReadAll(const std::string& path, LogFormat format = LogFormat::kAuto,
                          LogStats* stats = nullptr) {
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

// Returns the records of type T among `items`.
template <typename T>
std::vector<T> RecordsOf(const std::vector<Item>& items) {
  std::vector<T> out;
  for (const auto& item : items) {
    if (item.record && std::holds_alternative<T>(*item.record)) {
      out.push_back(std::get<T>(*item.record));
    }
  }
  return out;
}

// Returns a text form of `record` with every number at full precision.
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

// Parses `line` as line 7 of "test.log"; REQUIREs an error and returns it.
Error ParseError(const std::string& line, LogFormat format = LogFormat::kCarmen) {
  LogStats stats;
  auto result = ParseLogLine(line, format, "test.log", 7, stats);
  INFO(line.substr(0, 80));
  REQUIRE_FALSE(result.ok());
  return result.error();
}

// Parses `line` and REQUIREs a record of type T.
template <typename T>
T ParseRecord(const std::string& line, LogFormat format = LogFormat::kCarmen) {
  LogStats stats;
  auto result = ParseLogLine(line, format, "test.log", 1, stats);
  INFO(line.substr(0, 80));
  INFO((result.ok() ? std::string() : result.error().ToString()));
  REQUIRE(result.ok());
  REQUIRE(result.value().has_value());
  REQUIRE(std::holds_alternative<T>(*result.value()));
  return std::get<T>(*result.value());
}

// Returns "FLASER n r.. pose odom ts host ts" with `n` ranges of 1.5.
std::string Flaser(int n) {
  std::string line = "FLASER " + std::to_string(n);
  for (int i = 0; i < n; ++i) line += " 1.5";
  return line + " 1 2 0.5 3 4 0.25 12.5 host 12.6";
}

// Returns a Wean laser line with `n` ranges of 100 cm.
std::string WeanLaser(int n) {
  std::string line = "L 100 200 0.5 125 200 0.5";
  for (int i = 0; i < n; ++i) line += " 100";
  return line + " 3.25";
}

TEST_CASE("Line sources split plain text into lines", "[log][lines]") {
  TempDir dir;
  SECTION("LF, CRLF, blank lines and a last line without end-of-line") {
    const std::string path = dir.File("a.txt");
    WriteBytes(path, "one\r\ntwo\n\nthree\r\n  \nlast");
    CHECK(ReadLines(path) == std::vector<std::string>{"one", "two", "", "three", "  ", "last"});
  }
  SECTION("an empty file has no lines") {
    const std::string path = dir.File("empty.txt");
    WriteBytes(path, "");
    CHECK(ReadLines(path).empty());
  }
  SECTION("a one-byte file") {
    const std::string path = dir.File("x.txt");
    WriteBytes(path, "x");
    CHECK(ReadLines(path) == std::vector<std::string>{"x"});
  }
  SECTION("lines longer than any buffer") {
    const std::string path = dir.File("long.txt");
    const std::string long_line(1000003, 'a');
    WriteBytes(path, "short\n" + long_line + "\r\n" + long_line);
    const auto lines = ReadLines(path);
    REQUIRE(lines.size() == 3);
    CHECK(lines[0] == "short");
    CHECK(lines[1] == long_line);
    CHECK(lines[2] == long_line);
  }
  SECTION("a NUL byte stays inside its line") {
    const std::string path = dir.File("nul.txt");
    const char kBytes[] = "ab\0cd\nnext\n";
    WriteBytes(path, std::string(kBytes, sizeof(kBytes) - 1));
    const auto lines = ReadLines(path);
    REQUIRE(lines.size() == 2);
    CHECK(lines[0] == std::string("ab\0cd", 5));
    CHECK(lines[1] == "next");
  }
}

TEST_CASE("A file that cannot be opened is an error naming it", "[log][lines]") {
  TempDir dir;
  const std::string missing = dir.File("no_such.log");
  auto source = OpenLineSource(missing);
  REQUIRE_FALSE(source.ok());
  CHECK(source.error().file == missing);
  CHECK_THAT(source.error().ToString(), Catch::Contains("no_such.log"));
  auto reader = LogReader::Open(missing);
  REQUIRE_FALSE(reader.ok());
  CHECK(reader.error().file == missing);

  auto folder = OpenLineSource(dir.File(""));
  CHECK_FALSE(folder.ok());
}

TEST_CASE("Gzip files read the same as plain ones", "[log][gzip]") {
  TempDir dir;
  const std::string plain = kDataDir + "/intel_excerpt.log";
  const std::string gz = dir.File("intel_excerpt.log.gz");
  WriteGzip(gz, ReadBytes(plain));
  REQUIRE(ReadBytes(gz).substr(0, 2) == "\x1f\x8b");
  CHECK(ReadLines(gz) == ReadLines(plain));

  LogStats plain_stats, gz_stats;
  const auto plain_items = ReadAll(plain, LogFormat::kAuto, &plain_stats);
  const auto gz_items = ReadAll(gz, LogFormat::kAuto, &gz_stats);
  REQUIRE(plain_items.size() == gz_items.size());
  for (std::size_t i = 0; i < plain_items.size(); ++i) {
    REQUIRE(plain_items[i].record);
    REQUIRE(gz_items[i].record);
    CHECK(Describe(*plain_items[i].record) == Describe(*gz_items[i].record));
  }
  CHECK(gz_stats.lines == plain_stats.lines);
  CHECK(gz_stats.records == plain_stats.records);

  SECTION("CRLF and a missing last end-of-line inside gzip") {
    const std::string path = dir.File("crlf.gz");
    WriteGzip(path, "a\r\nb\nc");
    CHECK(ReadLines(path) == std::vector<std::string>{"a", "b", "c"});
  }
}

TEST_CASE("A truncated gzip log delivers its whole lines, then ends with an error",
          "[log][gzip][bad_inputs]") {
  TempDir dir;
  const std::string plain = kDataDir + "/intel_excerpt.log";
  const std::string whole = dir.File("whole.log.gz");
  WriteGzip(whole, ReadBytes(plain));
  const std::string bytes = ReadBytes(whole);
  const std::vector<std::string> want = ReadLines(plain);

  auto intact = OpenLineSource(whole);
  REQUIRE(intact.ok());
  while (intact.value()->NextLine()) {
  }
  CHECK(intact.value()->status().ok());

  for (const double keep : {0.3, 0.6, 0.95}) {
    INFO("kept " << keep << " of the compressed bytes");
    const std::string cut = dir.File("cut.log.gz");
    WriteBytes(cut, bytes.substr(0, static_cast<std::size_t>(keep * bytes.size())));
    auto source = OpenLineSource(cut);
    REQUIRE(source.ok());
    std::vector<std::string> got;
    while (auto line = source.value()->NextLine()) got.push_back(*line);
    // Only whole lines, and the same as the plain file's first ones.
    REQUIRE(got.size() < want.size());
    CHECK(std::equal(got.begin(), got.end(), want.begin()));
    const Status& status = source.value()->status();
    REQUIRE_FALSE(status.ok());
    CHECK(status.error().file == cut);
    CHECK(status.error().line == static_cast<int>(got.size()) + 1);
    CHECK_THAT(status.error().message, Catch::Contains("truncated gzip"));
    // The reader passes the source's verdict on.
    auto reader = LogReader::Open(cut);
    REQUIRE(reader.ok());
    while (true) {
      auto next = reader.value()->Next();
      if (next.ok() && !next.value()) break;
    }
    CHECK_FALSE(reader.value()->source_status().ok());
  }
}

TEST_CASE("A line longer than the cap ends a file's lines with an error naming it",
          "[log][bad_inputs]") {
  TempDir dir;
  for (const bool gzip : {false, true}) {
    INFO((gzip ? "gzip" : "plain"));
    const std::string path = dir.File(gzip ? "long.log.gz" : "long.log");
    const std::string text = "ODOM 1 2 3\nODOM 4 5 6\n" + std::string(300, 'x') + "\nODOM 7 8 9\n";
    if (gzip) {
      WriteGzip(path, text);
    } else {
      WriteBytes(path, text);
    }
    auto source = OpenLineSource(path, 100);
    REQUIRE(source.ok());
    std::vector<std::string> got;
    while (auto line = source.value()->NextLine()) got.push_back(*line);
    CHECK(got == std::vector<std::string>{"ODOM 1 2 3", "ODOM 4 5 6"});
    const Status& status = source.value()->status();
    REQUIRE_FALSE(status.ok());
    CHECK(status.error().line == 3);
    CHECK_THAT(status.error().message, Catch::Contains("longer than 100 bytes"));
    // Under the default cap the same file reads whole.
    CHECK(ReadLines(path).size() == 4);
  }
}

// Checks the line, record and malformed-line counts of `stats`.
void CheckCounts(const LogStats& stats, std::int64_t lines, std::int64_t records,
                 std::int64_t malformed) {
  CHECK(stats.lines == lines);
  CHECK(stats.records == records);
  CHECK(stats.malformed == malformed);
}

TEST_CASE("The Intel CARMEN excerpt parses to its values", "[log][carmen]") {
  LogStats stats;
  const auto items = ReadAll(kDataDir + "/intel_excerpt.log", LogFormat::kAuto, &stats);
  CheckCounts(stats, 37, 34, 0);
  CHECK(stats.skipped_by_type.empty());

  const auto params = RecordsOf<ParamRecord>(items);
  REQUIRE(params.size() == 2);
  CHECK(params[0].name == "robot_frontlaser_offset");
  CHECK(params[0].value == "0.0");
  CHECK(params[1].name == "robot_rearlaser_offset");

  const auto odoms = RecordsOf<OdometryRecord>(items);
  REQUIRE(odoms.size() == 28);
  CHECK(odoms[0].timestamp == Approx(0.000246));
  // Line 13: ODOM 0.698035 -0.013284 -0.030728 0 0 0 31.0891 pippo 31.0891
  CHECK(odoms[7].odom.x == Approx(0.698035));
  CHECK(odoms[7].odom.y == Approx(-0.013284));
  CHECK(odoms[7].odom.theta == Approx(-0.030728));
  CHECK(odoms[7].timestamp == Approx(31.0891));

  const auto scans = RecordsOf<LaserRecord>(items);
  REQUIRE(scans.size() == 2);
  const LaserRecord& scan = scans[0];
  REQUIRE(scan.ranges.size() == 180);
  CHECK(scan.ranges[0] == Approx(1.09));
  CHECK(scan.ranges[1] == Approx(1.08));
  CHECK(scan.ranges[17] == Approx(1.0));
  CHECK(scan.ranges[178] == Approx(1.22));
  CHECK(scan.ranges[179] == Approx(1.23));
  CheckPose(scan.laser_odom, 0.698035, -0.013284, -0.460915);
  CHECK(scan.robot_odom.theta == Approx(-0.460915));
  CHECK(scan.timestamp == Approx(32.9068));
  CHECK(scan.max_range == 0);
  CHECK(scans[1].ranges[0] == Approx(1.72));
  CHECK(scans[1].ranges[179] == Approx(2.15));
  CHECK(scans[1].timestamp == Approx(35.1051));

  const auto truths = RecordsOf<TruePoseRecord>(items);
  REQUIRE(truths.size() == 2);
  CHECK(truths[0].truth.x == Approx(0.600266));
  CHECK(truths[0].truth.y == Approx(-0.032033));
  CHECK(truths[0].truth.theta == Approx(-0.354665));
  CHECK(truths[0].odom.x == Approx(0.698035));
  CHECK(truths[0].odom.theta == Approx(-0.460915));
  CHECK(truths[1].truth.x == Approx(0.682310));
  CHECK(truths[1].timestamp == Approx(35.1051));

  // The order of the file: ..., ODOM, FLASER, TRUEPOS, ODOM, ...
  REQUIRE(items.size() == 34);
  CHECK(std::holds_alternative<OdometryRecord>(*items[18].record));
  CHECK(std::holds_alternative<LaserRecord>(*items[19].record));
  CHECK(std::holds_alternative<TruePoseRecord>(*items[20].record));
}

TEST_CASE("FLASER beams are 180/n degrees apart from -90 degrees", "[log][carmen]") {
  const auto scan = ParseRecord<LaserRecord>(Flaser(180));
  CHECK(scan.start_angle == Approx(-kPi / 2));
  CHECK(scan.angular_resolution == Approx(DegreesToRadians(1.0)));
  const auto beam = [&scan](int k) { return scan.start_angle + k * scan.angular_resolution; };
  CHECK(RadiansToDegrees(beam(0)) == Approx(-90.0));
  CHECK(RadiansToDegrees(beam(90)) == Approx(0.0).margin(1e-9));
  CHECK(RadiansToDegrees(beam(179)) == Approx(89.0));
  CheckPose(scan.laser_odom, 1, 2, 0.5);
  CheckPose(scan.robot_odom, 3, 4, 0.25);
  CHECK(scan.timestamp == 12.5);

  const auto scan361 = ParseRecord<LaserRecord>(Flaser(361));
  CHECK(scan361.ranges.size() == 361);
  CHECK(scan361.angular_resolution == Approx(kPi / 361));
  CHECK(ParseRecord<LaserRecord>(Flaser(0)).ranges.empty());
}

TEST_CASE("Range values are kept as read", "[log][carmen]") {
  const auto scan =
      ParseRecord<LaserRecord>("FLASER 6 nan inf -1.5 1e300 1e400 -inf 0 0 0 0 0 0 1 h 1");
  REQUIRE(scan.ranges.size() == 6);
  CHECK(std::isnan(scan.ranges[0]));
  CHECK(std::isinf(scan.ranges[1]));
  CHECK(scan.ranges[1] > 0);
  CHECK(scan.ranges[2] == -1.5);
  CHECK(scan.ranges[3] == 1e300);
  CHECK(std::isinf(scan.ranges[4]));
  CHECK(std::isinf(scan.ranges[5]));
  CHECK(scan.ranges[5] < 0);
}

TEST_CASE("Other CARMEN messages", "[log][carmen]") {
  SECTION("ODOM with velocities") {
    const auto odom = ParseRecord<OdometryRecord>("ODOM 1.5 -2.25 3.0 0.4 -0.1 0 100.5 host 100.6");
    CheckPose(odom.odom, 1.5, -2.25, 3.0);
    CHECK(odom.translational_velocity == 0.4);
    CHECK(odom.rotational_velocity == -0.1);
    CHECK(odom.timestamp == 100.5);
  }
  SECTION("a line without the trailing timestamps gets timestamp 0") {
    const auto odom = ParseRecord<OdometryRecord>("ODOM 1 2 3 0 0 0");
    CHECK(odom.odom.theta == 3);
    CHECK(odom.timestamp == 0);
    CHECK(ParseRecord<TruePoseRecord>("TRUEPOS 1 2 3 4 5 6 7.5").timestamp == 7.5);
  }
  SECTION("tabs and surrounding spaces") {
    const auto odom = ParseRecord<OdometryRecord>("  ODOM\t1 2\t 3 0 0 0 5 h 5  ");
    CHECK(odom.odom.y == 2);
    CHECK(odom.timestamp == 5);
  }
  SECTION("ROBOTLASER1") {
    const auto scan = ParseRecord<LaserRecord>(
        "ROBOTLASER1 0 -1.5 3.0 0.75 30.0 0.01 0 5 1 2 3 4 5 2 100 200 "
        "1.1 2.2 0.3 0.9 2.0 0.3 0.5 0.1 0.2 0.3 0.4 55.5 host 55.6");
    CHECK(scan.start_angle == -1.5);
    CHECK(scan.angular_resolution == 0.75);
    CHECK(scan.max_range == 30.0);
    CHECK(scan.ranges == std::vector<double>{1, 2, 3, 4, 5});
    CheckPose(scan.laser_odom, 1.1, 2.2, 0.3);
    CHECK(scan.robot_odom.x == 0.9);
    CHECK(scan.robot_odom.y == 2.0);
    CHECK(scan.timestamp == 55.5);
  }
  SECTION("SONAR") {
    const auto sonar = ParseRecord<SonarRecord>(
        "SONAR 0.26 3 1.5 2.5 3.5 0.1 0 0 0 0.1 1.57 -0.1 0 -1.57 9.5 host 9.6");
    CHECK(sonar.cone_angle == 0.26);
    CHECK(sonar.ranges == std::vector<double>{1.5, 2.5, 3.5});
    REQUIRE(sonar.sensor_poses.size() == 3);
    CHECK(sonar.sensor_poses[0].x == 0.1);
    CHECK(sonar.sensor_poses[1].y == 0.1);
    CHECK(sonar.sensor_poses[1].theta == 1.57);
    CHECK(sonar.sensor_poses[2].x == -0.1);
    CHECK(sonar.sensor_poses[2].theta == -1.57);
    CHECK(sonar.timestamp == 9.5);
  }
  SECTION("PARAM without host and timestamp") {
    const auto param = ParseRecord<ParamRecord>("PARAM robot_width 0.5");
    CHECK(param.name == "robot_width");
    CHECK(param.value == "0.5");
  }
}

TEST_CASE("Comments, blank lines and unknown types give no record", "[log][carmen]") {
  LogStats stats;
  for (const std::string line :
       {"", "   ", "\t\r", "# comment", "  # indented comment", "# caf\xc3\xa9 (UTF-8)"}) {
    auto result = ParseLogLine(line, LogFormat::kCarmen, "t", 1, stats);
    REQUIRE(result.ok());
    CHECK_FALSE(result.value().has_value());
  }
  CHECK(stats.skipped_by_type.empty());

  TempDir dir;
  const std::string path = dir.File("mixed.log");
  WriteBytes(path,
             "# header\n"
             "SYNC 1 2 3\n"
             "ODOM 1 2 3 0 0 0 1 h 1\n"
             "RAWLASER1 0 0 0 0 0 0 0 1 h 1\n"
             "\n"
             "SYNC 4\n"
             "RLASER 2 1 1 0 0 0 0 0 0 1 h 1\n"
             "TRUEPOS 1 2 3 4 5 6 2 h 2\n");
  const auto items = ReadAll(path, LogFormat::kAuto, &stats);
  REQUIRE(items.size() == 2);
  CHECK(std::holds_alternative<OdometryRecord>(*items[0].record));
  CHECK(std::holds_alternative<TruePoseRecord>(*items[1].record));
  CheckCounts(stats, 8, 2, 0);
  CHECK(stats.skipped_by_type ==
        std::map<std::string, std::int64_t>{{"RAWLASER1", 1}, {"RLASER", 1}, {"SYNC", 2}});
}

TEST_CASE("The Wean excerpt parses in metres", "[log][wean]") {
  LogStats stats;
  const auto items = ReadAll(kDataDir + "/wean_excerpt.log", LogFormat::kAuto, &stats);
  CheckCounts(stats, 12, 12, 0);
  const auto scans = RecordsOf<LaserRecord>(items);
  const auto odoms = RecordsOf<OdometryRecord>(items);
  REQUIRE(scans.size() == 3);
  REQUIRE(odoms.size() == 9);
  // L -94.234001 -139.953995 -1.342158 -88.567719 -164.303391 -1.342158 66 66 ... 70 0.025466
  const LaserRecord& scan = scans[0];
  CheckPose(scan.robot_odom, -0.94234001, -1.39953995, -1.342158);
  CheckPose(scan.laser_odom, -0.88567719, -1.64303391, -1.342158);
  // The laser is about 25 cm ahead of the robot centre.
  CHECK(PositionDistance(scan.laser_odom, scan.robot_odom) == Approx(0.25).margin(0.01));
  REQUIRE(scan.ranges.size() == 180);
  CHECK(scan.ranges[0] == Approx(0.66));
  CHECK(scan.ranges[179] == Approx(0.70));
  CHECK(scan.start_angle == Approx(-kPi / 2));
  CHECK(scan.angular_resolution == Approx(kPi / 180));
  CHECK(scan.max_range == 0);
  CHECK(scan.timestamp == Approx(0.025466));
  CHECK(odoms[0].odom.x == Approx(-0.94234001));
  CHECK(odoms[0].odom.theta == Approx(-1.342158));
  CHECK(odoms[0].timestamp == Approx(0.025863));
  CHECK(odoms[8].timestamp == Approx(0.519778));

  SECTION("8191 cm (no return) is kept as 81.91 m") {
    std::string line = "L 0 0 0 25 0 0 8191";
    for (int i = 1; i < 180; ++i) line += " 350";
    line += " 1.0";
    const auto wean = ParseRecord<LaserRecord>(line, LogFormat::kWean);
    CHECK(wean.ranges[0] == Approx(81.91));
    CHECK(wean.ranges[1] == Approx(3.5));
    CHECK(wean.laser_odom.x == Approx(0.25));
  }
}

TEST_CASE("Auto-detection looks at the first message line", "[log][auto]") {
  TempDir dir;
  SECTION("comments before a Wean line") {
    const std::string path = dir.File("w.log");
    WriteBytes(path, "# notes\n\nO 100 200 0.5 1.0\n");
    const auto items = ReadAll(path);
    REQUIRE(items.size() == 1);
    const auto odom = std::get<OdometryRecord>(*items[0].record);
    CHECK(odom.odom.x == Approx(1.0));
    CHECK(odom.odom.y == Approx(2.0));
  }
  SECTION("once CARMEN, a later O line is an unknown CARMEN type") {
    const std::string path = dir.File("c.log");
    WriteBytes(path, "ODOM 1 2 3 0 0 0 1 h 1\nO 100 200 0.5 1.0\n");
    LogStats stats;
    const auto items = ReadAll(path, LogFormat::kAuto, &stats);
    REQUIRE(items.size() == 1);
    CHECK(stats.skipped_by_type["O"] == 1);
  }
  SECTION("a forced format is used") {
    const std::string path = dir.File("f.log");
    WriteBytes(path, "O 100 200 0.5 1.0\n");
    LogStats stats;
    CHECK(ReadAll(path, LogFormat::kCarmen, &stats).empty());
    CHECK(stats.skipped_by_type["O"] == 1);
  }
}

TEST_CASE("The end-to-end Intel head log holds 60 scans", "[log][gzip]") {
  const std::string path = test::IntelLogPath();
  REQUIRE(ReadBytes(path).substr(0, 2) == "\x1f\x8b");
  LogStats stats;
  const auto items = ReadAll(path, LogFormat::kAuto, &stats);
  CHECK(stats.malformed == 0);
  CHECK(RecordsOf<LaserRecord>(items).size() == 60);
  const auto truths = RecordsOf<TruePoseRecord>(items);
  REQUIRE(truths.size() == 60);
  REQUIRE(items.back().record);
  REQUIRE(std::holds_alternative<TruePoseRecord>(*items.back().record));
  CHECK(truths.back().truth.x == Approx(1.447470));
  CHECK(truths.back().truth.y == Approx(-18.869800));
  CHECK(truths.back().truth.theta == Approx(3.147300));
  CHECK(stats.lines == 1305);
}

// Checks that `error` is located at test.log line 7, field `field`.
void CheckError(const Error& error, const std::string& field) {
  INFO(error.ToString());
  CHECK(error.file == "test.log");
  CHECK(error.line == 7);
  CHECK(error.field == field);
  CHECK_FALSE(error.message.empty());
  CHECK_THAT(error.ToString(), Catch::StartsWith("test.log:7: " + field + ": "));
}

// A malformed line and the field its error names.
struct BadLine {
  std::string line;
  std::string field;
};

// Checks that each of `lines`, parsed in `format`, gives its error (see CheckError).
void CheckErrors(const std::vector<BadLine>& lines, LogFormat format = LogFormat::kCarmen) {
  for (const BadLine& bad : lines) {
    INFO(bad.line);
    CheckError(ParseError(bad.line, format), bad.field);
  }
}

TEST_CASE("Malformed CARMEN lines name the file, line and field", "[log][malformed]") {
  SECTION("too few fields") {
    CheckErrors({
        {"ODOM 1 2", "ODOM theta"},
        {"ODOM", "ODOM x"},
        {"TRUEPOS 1 2 3 4 5", "TRUEPOS odom_theta"},
        {"PARAM name_only", "PARAM value"},
        {"FLASER", "FLASER n"},
    });
  }
  SECTION("non-numeric fields") {
    CheckErrors({
        {"ODOM 1 2 3abc 0 0 0 1 h 1", "ODOM theta"},
        {"ODOM 1 2 3 fast 0 0 1 h 1", "ODOM tv"},
        {"ODOM 1 2 3 0 0 0 noon h 1", "ODOM ipc_timestamp"},
        {"FLASER 3 1 x 3 0 0 0 0 0 0 1 h 1", "FLASER r2"},
        {"FLASER 3 1 2 3 0 0 0 0 0 0x10 1 h 1", "FLASER odom_theta"},
        {"FLASER 3.0 1 2 3 0 0 0 0 0 0 1 h 1", "FLASER n"},
        {"FLASER three 1 2 3 0 0 0 0 0 0 1 h 1", "FLASER n"},
        {"ODOM 1 2 +-3 0 0 0 1 h 1", "ODOM theta"},
        {"ODOM 1 2 3.0.1 0 0 0 1 h 1", "ODOM theta"},
    });
  }
  SECTION("counts: negative, absurd, larger than the line") {
    CheckErrors({
        {"FLASER -1 0 0 0 0 0 0 1 h 1", "FLASER n"},
        {"FLASER 100001 1 2 3", "FLASER n"},
        {"FLASER 99999999999999999999 1 2", "FLASER n"},
        {"FLASER 184 " + Flaser(180).substr(11), "FLASER n"},
        {"FLASER 190 1 2 3 0 0 0 0 0 0 1 h 1", "FLASER n"},
        {"SONAR 0.3 3 1 2 0 0 0 1 h 1", "SONAR n"},
        {"SONAR 0.3 2 1 2 0 0 0 1 h 1", "SONAR y2"},
        {"ROBOTLASER1 0 -1.5 3 0.75 30 0.01 0 2 1 2 5 1 2 3", "ROBOTLASER1 n"},
        {"ROBOTLASER1 0 -1.5 3 0.75 30 0.01 0 2 1 2 5 1 2 3 0 0 0 0 0 0 0 0 0 0 0",
         "ROBOTLASER1 n_rem"},
    });
    // Without the optional trailer this n would fit: the shift shows at the timestamp.
    const Error shifted = ParseError("FLASER 181 " + Flaser(180).substr(11));
    CheckError(shifted, "FLASER ipc_timestamp");
    CHECK_THAT(shifted.message, Catch::Contains("count"));
  }
  SECTION("a count smaller than the readings shows as extra fields") {
    CheckError(ParseError("FLASER 179 " + Flaser(180).substr(11)), "FLASER");
  }
  SECTION("NaN or inf in a pose, geometry or timestamp") {
    CheckErrors({
        {"TRUEPOS nan 0 0 0 0 0 1 h 1", "TRUEPOS true_x"},
        {"FLASER 2 1 2 inf 0 0 0 0 0 1 h 1", "FLASER x"},
        {"FLASER 2 1 2 0 0 0 0 0 -nan 1 h 1", "FLASER odom_theta"},
        {"ODOM 1 2 3 0 0 0 nan h 1", "ODOM ipc_timestamp"},
        {"SONAR 0.3 1 1.0 0 inf 0 1 h 1", "SONAR y1"},
        {"SONAR 0.3 2 1.0 1.0 0 0 0 0 0 nan 1 h 1", "SONAR theta2"},
        {"ROBOTLASER1 0 -1.5 3 0.75 inf 0.01 0 0 0 0 0 0 0 0 0 0 0 0 0 0 1 h 1",
         "ROBOTLASER1 max_range"},
    });
  }
  SECTION("binary garbage") {
    const char kNul[] = "ODOM 1 2\0 3 0 0 0 1 h 1";
    const char kPng[] = "\x89PNG\x0d\x0a\x1a\x0a\x00\x00";
    CheckErrors({
        {std::string(kNul, sizeof(kNul) - 1), "line"},
        {std::string(kPng, sizeof(kPng) - 1), "line"},
        {"ODOM 1 2 3 0 0 0 1 h\xff 1", "line"},
        {"\x1b[31mODOM 1 2 3", "line"},
        {"12.5 3 4", "message name"},
        {"OD-OM 1 2 3", "message name"},
    });
  }
}

TEST_CASE("Malformed Wean lines name the file, line and field", "[log][malformed]") {
  CheckErrors(
      {
          {"O 1 2 3", "O ts"},
          {"O 1 2 3 4 5", "O"},
          {"O 1 2 x 4", "O theta"},
          {"O 1 2 nan 4", "O theta"},
          {WeanLaser(179), "L ts"},
          {WeanLaser(100), "L r102"},
          {WeanLaser(181), "L"},
          {"L 1 2 3 4 5", "L thetal"},
      },
      LogFormat::kWean);
  CHECK(ParseRecord<LaserRecord>(WeanLaser(180), LogFormat::kWean).ranges.size() == 180);
}

TEST_CASE("The reader reports a malformed line and reads on", "[log][malformed]") {
  TempDir dir;
  const std::string path = dir.File("bad.log");
  const char kBytes[] =
      "ODOM 1 2 3 0 0 0 1 h 1\n"
      "FLASER 190 1 2 3 0 0 0 0 0 0 1 h 1\n"
      "ODOM 1 2 \0 0 0 0 1 h 1\n"
      "TRUEPOS nan 0 0 0 0 0 1 h 1\n"
      "# fine\n"
      "ODOM 4 5 6 0 0 0 2 h 2\n"
      "FLASER 180 1.0 1.0 1.";
  WriteBytes(path, std::string(kBytes, sizeof(kBytes) - 1));
  LogStats stats;
  const auto items = ReadAll(path, LogFormat::kAuto, &stats);
  REQUIRE(items.size() == 6);
  CHECK(std::holds_alternative<OdometryRecord>(*items[0].record));
  REQUIRE(items[1].error);
  CHECK(items[1].error->file == path);
  CHECK(items[1].error->line == 2);
  CHECK(items[1].error->field == "FLASER n");
  REQUIRE(items[2].error);
  CHECK(items[2].error->line == 3);
  CHECK(items[2].error->field == "line");
  REQUIRE(items[3].error);
  CHECK(items[3].error->line == 4);
  CHECK(items[3].error->field == "TRUEPOS true_x");
  REQUIRE(items[4].record);
  CHECK(std::get<OdometryRecord>(*items[4].record).odom.x == 4);
  // The log ends in the middle of a scan.
  REQUIRE(items[5].error);
  CHECK(items[5].error->line == 7);
  CHECK(items[5].error->field == "FLASER n");
  CheckCounts(stats, 7, 2, 4);
}

TEST_CASE("Mangled real lines never crash the parser", "[log][malformed]") {
  const std::string text =
      ReadBytes(kDataDir + "/intel_excerpt.log") + "\n" + ReadBytes(kDataDir + "/wean_excerpt.log");
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  REQUIRE(lines.size() > 40);
  std::uint32_t state = 12345;
  const auto next_random = [&state]() {  // a fixed LCG, so failures repeat
    state = state * 1664525u + 1013904223u;
    return state >> 8;
  };
  int errors = 0;
  for (int trial = 0; trial < 3000; ++trial) {
    std::string line = lines[next_random() % lines.size()];
    const int edits = 1 + static_cast<int>(next_random() % 4);
    for (int e = 0; e < edits && !line.empty(); ++e) {
      const std::size_t at = next_random() % line.size();
      switch (next_random() % 4) {
        case 0:  // any byte
          line[at] = static_cast<char>(next_random() & 0xff);
          break;
        case 1:  // cut the line short
          line.resize(at);
          break;
        case 2:  // drop a byte
          line.erase(at, 1);
          break;
        default:  // a separator or a sign
          line[at] = " -e.+n"[next_random() % 6];
          break;
      }
    }
    LogStats stats;
    const auto result = ParseLogLine(line, LogFormat::kAuto, "fuzz.log", trial + 1, stats);
    if (!result.ok()) {
      ++errors;
      CHECK(result.error().file == "fuzz.log");
      CHECK(result.error().line == trial + 1);
      CHECK_FALSE(result.error().field.empty());
    }
  }
  CHECK(errors > 100);
}

}  // namespace
}  // namespace amloc
