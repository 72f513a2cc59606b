// The CMU Wean Hall .dat map: axis convention, thresholds, gzip, malformed files.
#include <catch2/catch.hpp>
#include <string>

#include "engine/map/map_loader.h"
#include "tests/map/test_files.h"
#include "tests/support/files.h"
#include "tests/support/refusals.h"
#include "tests/support/temp_dir.h"
#include "tests/support/value_of.h"

namespace amloc {
namespace {

using test::CheckMissingRefused;
using test::CheckRefused;
using test::kF;
using test::kO;
using test::kU;
using test::MapFixture;
using test::TempDir;
using test::ValueOf;

const std::string kHeader =
    "robot_specifications->global_mapsize_x                 30\n"
    "robot_specifications->global_mapsize_y                 20\n"
    "robot_specifications->resolution                       10\n"
    "robot_specifications->autoshifted_x                    0\n"
    "robot_specifications->autoshifted_y                    0\n"
    "\n";

TEST_CASE("Wean map: line i is x = i, value j on it is y = j", "[map][wean]") {
  const OccupancyMap m = ValueOf(LoadWeanMap(MapFixture("wean_crop.dat")));
  // "global_map[0]: 16 22": 22 lines (x) of 16 values (y).
  CHECK(m.width == 22);
  CHECK(m.height == 16);
  CHECK(m.resolution == Approx(0.1));
  CHECK(m.origin_x == 0);
  CHECK(m.origin_y == 0);
  CHECK(m.origin_yaw == 0);
  CHECK(m.source == MapFixture("wean_crop.dat"));
  // Line 0: 0.850 0.850 -1 …; line 4 starts 0.877.
  CHECK(m.At(0, 0) == kF);
  CHECK(m.At(0, 1) == kF);
  CHECK(m.At(0, 2) == kU);
  CHECK(m.At(0, 4) == kU);
  CHECK(m.At(4, 0) == kF);
  // Line 5 value 8 is 0.182 (occupied); line 8 value 5 is 0.935 (free).
  CHECK(m.At(5, 8) == kO);
  CHECK(m.At(8, 5) == kF);
  // Line 3 value 8 is 0.798: just under the free threshold.
  CHECK(m.At(3, 8) == kU);
  // Line 12 value 8 is 0.001.
  CHECK(m.At(12, 8) == kO);
}

TEST_CASE("Wean map: values are P(free) with thresholds 0.8 and 0.2", "[map][wean]") {
  TempDir dir;
  const std::string path = dir.Write(
      "t.dat", kHeader + "global_map[0]: 9 1\n-1 -0.5 0.8 0.7999 0.2 0.2001 1.000 0.0 0.5\n");
  const Result<OccupancyMap> r = LoadWeanMap(path);
  REQUIRE(r.ok());
  CHECK(r.value().cells == std::vector<CellState>{kU, kU, kF, kU, kO, kU, kF, kO, kU});
}

TEST_CASE("Wean map: gzip and plain files give the same map", "[map][wean]") {
  TempDir dir;
  const std::string gz_path = dir.File("wean_crop.dat.gz");
  test::WriteGzip(gz_path, test::ReadBytes(MapFixture("wean_crop.dat")));
  const Result<OccupancyMap> plain = LoadWeanMap(MapFixture("wean_crop.dat"));
  const Result<OccupancyMap> packed = LoadMap(gz_path);
  REQUIRE(plain.ok());
  REQUIRE(packed.ok());
  CHECK(packed.value().cells == plain.value().cells);
  CHECK(packed.value().width == plain.value().width);
}

TEST_CASE("Wean map: malformed files name the file, line and field", "[map][wean][errors]") {
  TempDir dir;
  const std::string map23 = "global_map[0]: 3 2\n";  // 2 lines of 3 values
  CheckRefused(
      dir, "bad.dat",
      {
          {"short file", kHeader + map23 + "1 1 1\n", 8, "global_map", "truncated"},
          {"no data", kHeader + map23, 7, "global_map", "truncated"},
          {"bad value", kHeader + map23 + "1 1 1\n1 x 1\n", 9, "global_map", "'x' is not a number"},
          {"value above 1", kHeader + map23 + "1 1.5 1\n1 1 1\n", 8, "global_map",
           "not a probability"},
          {"nan value", kHeader + map23 + "1 nan 1\n1 1 1\n", 8, "global_map", "not a number"},
          {"short row", kHeader + map23 + "1 1\n1 1 1\n", 8, "global_map", "row has 2 values"},
          {"long row", kHeader + map23 + "1 1 1 1\n1 1 1\n", 8, "global_map", "more than 3"},
          {"no size line", kHeader, 6, "global_map[0]", "file ended"},
          {"bad size line", kHeader + "global_map[0]: 3\n", 7, "global_map[0]", "two positive"},
          {"zero size", kHeader + "global_map[0]: 0 3\n", 7, "global_map[0]", "two positive"},
          {"huge size", kHeader + "global_map[0]: 100000 100000\n", 7, "global_map[0]",
           "too large"},
          {"bad header line", "hello world\n" + map23, 1, "header", "robot_specifications"},
          {"bad resolution", "robot_specifications->resolution ten\n" + map23, 1, "resolution",
           "one number"},
          {"zero resolution", "robot_specifications->resolution 0\n" + map23, 1, "resolution",
           "positive"},
          {"no resolution",
           "robot_specifications->global_mapsize_x 30\n" + map23 + "1 1 1\n1 1 1\n", 0,
           "resolution", "no 'robot_specifications->resolution'"},
          {"empty file", "", 0, "global_map[0]", "file ended"},
      },
      LoadWeanMap);
  CheckMissingRefused(dir.File("none.dat"), LoadWeanMap);
}

TEST_CASE("Wean map: blank lines between rows are skipped", "[map][wean]") {
  TempDir dir;
  const Result<OccupancyMap> r =
      LoadWeanMap(dir.Write("b.dat", kHeader + "global_map[0]: 2 2\n1 0\n\n-1 1\n"));
  REQUIRE(r.ok());
  CHECK(r.value().At(0, 0) == kF);
  CHECK(r.value().At(0, 1) == kO);
  CHECK(r.value().At(1, 0) == kU);
  CHECK(r.value().At(1, 1) == kF);
}

}  // namespace
}  // namespace amloc
