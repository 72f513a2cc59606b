// Parsing CARMEN and Wean logs: real excerpts to their values, every message type,
// comments and unknown types, format auto-detection and the Intel head log.
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "engine/log/log_reader.h"
#include "engine/log/scan_reader.h"
#include "tests/log/log_test_helpers.h"
#include "tests/support/files.h"
#include "tests/support/intel.h"
#include "tests/support/temp_dir.h"

namespace amloc {
namespace {

using test::CheckCounts;
using test::CheckPose;
using test::Flaser;
using test::ParseRecord;
using test::ReadAll;
using test::ReadBytes;
using test::RecordsOf;
using test::TempDir;
using test::WriteBytes;

const std::string& kDataDir = test::kLogDataDir;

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

TEST_CASE("FirstScanKind names the kind of the first range scan", "[log][auto]") {
  TempDir dir;
  const std::string sonar = dir.Write(
      "sonar.log", "PARAM robot b21\nODOM 0 0 0 0 0 0 1 h 1\nnot a line\n"
                   "SONAR 0.26 3 1.5 2.5 3.5 0.1 0 0 0 0.1 1.57 -0.1 0 -1.57 9.5 host 9.6\n");
  Result<SensorKind> kind = FirstScanKind(sonar, LogFormat::kAuto);
  REQUIRE(kind.ok());
  CHECK(kind.value() == SensorKind::kSonar);
  kind = FirstScanKind(test::IntelLogPath(), LogFormat::kAuto);
  REQUIRE(kind.ok());
  CHECK(kind.value() == SensorKind::kLaser);
  const Result<SensorKind> none =
      FirstScanKind(dir.Write("odom.log", "ODOM 0 0 0 0 0 0 1 h 1\n"), LogFormat::kAuto);
  REQUIRE_FALSE(none.ok());
  CHECK_THAT(none.error().message, Catch::Contains("no laser or sonar scans"));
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

}  // namespace
}  // namespace amloc
