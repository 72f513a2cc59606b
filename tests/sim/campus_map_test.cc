// The campus (maps/campus.yaml, made by maps/make_campus.py) is a kilometre square
// of free space at 0.1 m, and its simulated laser log (maps/campus_laser.log.gz)
// holds what maps/README.md says: 626 scans, each with its true pose, along a
// route of more than 300 m that never leaves the free space.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <cstddef>
#include <memory>
#include <optional>
#include <string>
#include <variant>

#include "engine/log/log_reader.h"
#include "tests/sim/sim_test_util.h"

namespace amloc {
namespace {

// Returns the state of the map pixel holding the world point (x, y) (the campus has yaw 0).
CellState StateAt(const OccupancyMap& map, double x, double y) {
  return map.At(static_cast<int>(std::floor((x - map.origin_x) / map.resolution)),
                static_cast<int>(std::floor((y - map.origin_y) / map.resolution)));
}

TEST_CASE("The campus map is a kilometre square of free space at 0.1 m") {
  const std::shared_ptr<const OccupancyMap> campus = test::RepoMap("campus");
  const OccupancyMap& map = *campus;
  CHECK(map.resolution == Approx(0.1));
  CHECK(map.width >= 10000);
  CHECK(map.height >= 10000);
  // The bounding box of the free pixels, and whether any pixel within it is unknown.
  int col_min = map.width, col_max = -1, row_min = map.height, row_max = -1;
  std::size_t free = 0, occupied = 0;
  for (int row = 0; row < map.height; ++row) {
    for (int col = 0; col < map.width; ++col) {
      const CellState state = map.cells[static_cast<std::size_t>(row) * map.width + col];
      if (state == CellState::kOccupied) ++occupied;
      if (state != CellState::kFree) continue;
      ++free;
      col_min = std::min(col_min, col);
      col_max = std::max(col_max, col);
      row_min = std::min(row_min, row);
      row_max = std::max(row_max, row);
    }
  }
  REQUIRE(col_max >= 0);
  CHECK((col_max - col_min + 1) * map.resolution >= 1000.0 - 1e-9);
  CHECK((row_max - row_min + 1) * map.resolution >= 1000.0 - 1e-9);
  // World (0, 0) is the lower-left corner of the free space (maps/README.md).
  CHECK(map.origin_x + col_min * map.resolution == Approx(0.0).margin(1e-6));
  CHECK(map.origin_y + row_min * map.resolution == Approx(0.0).margin(1e-6));
  // Buildings and outdoor things, not an empty square: 2-30 % of it is occupied.
  const double occupied_share = static_cast<double>(occupied) / (free + occupied);
  CHECK(occupied_share > 0.02);
  CHECK(occupied_share < 0.30);
  // Only the margin outside the fence is unknown.
  std::size_t unknown_inside = 0;
  for (int row = row_min; row <= row_max; ++row) {
    for (int col = col_min; col <= col_max; ++col) {
      unknown_inside +=
          map.cells[static_cast<std::size_t>(row) * map.width + col] == CellState::kUnknown;
    }
  }
  CHECK(unknown_inside == 0);
  CHECK(StateAt(map, -0.6, 500.0) == CellState::kUnknown);
  CHECK(StateAt(map, -0.1, 500.0) == CellState::kOccupied);  // the fence
  CHECK(StateAt(map, 300.0, 341.2) == CellState::kFree);     // the log's start, a street
}

TEST_CASE("The campus laser log has 626 scans, each with a true pose in free space") {
  const std::shared_ptr<const OccupancyMap> campus = test::RepoMap("campus");
  Result<std::unique_ptr<LogReader>> opened =
      LogReader::Open(std::string(AMLOC_MAPS_DIR) + "/campus_laser.log.gz");
  REQUIRE(opened.ok());
  LogReader& reader = *opened.value();
  int scans = 0, truths = 0, odometry = 0, off_free_space = 0;
  double route_m = 0;
  std::optional<Pose2> last;
  while (true) {
    Result<std::optional<LogRecord>> next = reader.Next();
    REQUIRE(next.ok());
    if (!next.value()) break;
    const LogRecord& record = *next.value();
    if (const auto* laser = std::get_if<LaserRecord>(&record)) {
      ++scans;
      CHECK(laser->ranges.size() == 180);
    } else if (const auto* truth = std::get_if<TruePoseRecord>(&record)) {
      ++truths;
      off_free_space += StateAt(*campus, truth->truth.x, truth->truth.y) != CellState::kFree;
      if (last) route_m += std::hypot(truth->truth.x - last->x, truth->truth.y - last->y);
      last = truth->truth;
    } else if (std::holds_alternative<OdometryRecord>(record)) {
      ++odometry;
    }
  }
  CHECK(reader.source_status().ok());
  CHECK(reader.stats().malformed == 0);
  CHECK(scans == 626);
  CHECK(truths == 626);
  CHECK(odometry == 6260);  // every 0.1 s
  CHECK(off_free_space == 0);
  CHECK(route_m > 300);
}

}  // namespace
}  // namespace amloc
