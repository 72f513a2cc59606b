#include "engine/control/clearance_map.h"

#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdint>
#include <limits>
#include <memory>
#include <optional>
#include <random>

#include "sim_test_util.h"

namespace amloc {
namespace {

// A 40 x 20 pixel map at 0.1 m: free inside, one-pixel wall around, and one
// occupied pixel at column 30, row 10.
std::shared_ptr<OccupancyMap> BoxMap() {
  auto map = std::make_shared<OccupancyMap>();
  map->width = 40;
  map->height = 20;
  map->resolution = 0.1;
  map->origin_x = -1.0;
  map->origin_y = 2.0;
  map->cells.assign(40 * 20, CellState::kFree);
  for (int r = 0; r < 20; ++r) {
    for (int c = 0; c < 40; ++c) {
      if (r == 0 || c == 0 || r == 19 || c == 39) map->cells[r * 40 + c] = CellState::kOccupied;
    }
  }
  map->cells[10 * 40 + 30] = CellState::kOccupied;
  return map;
}

TEST_CASE("ClearanceMap is a safe lower bound of the distance to blocked pixels") {
  auto map = BoxMap();
  ClearanceMap clearance(map);
  // World (0.05, 3.05) is the centre of pixel (10, 10): the nearest blocked pixel
  // is in the top wall (row 19), centres 0.9 m apart.
  CHECK(clearance.At(0.05, 3.05) == Approx(0.9 - 0.1 * std::sqrt(0.5)).margin(1e-6));
  // 2 cm off the centre, the bound shrinks by those 2 cm.
  CHECK(clearance.At(0.07, 3.05) == Approx(0.9 - 0.1 * std::sqrt(0.5) - 0.02).margin(1e-6));
  // Inside a wall pixel or outside the map: no room.
  CHECK(clearance.At(-0.95, 3.05) == 0.0);
  CHECK(clearance.At(-2.0, 3.05) == 0.0);
  // Next to the single occupied pixel (column 30 = world x 2.0–2.1).
  CHECK(clearance.At(1.75, 3.05) == Approx(0.3 - 0.1 * std::sqrt(0.5)).margin(1e-6));
  // The bound never overstates: every disc that Fits is free pixel by pixel.
  for (double x = -0.9; x < 2.9; x += 0.037) {
    for (double y = 2.1; y < 3.9; y += 0.041) {
      const double room = clearance.At(x, y);
      if (room > 0.02) CHECK(test::DiscIsFree(*map, x, y, room - 1e-9));
    }
  }
}

TEST_CASE("NearestRoom finds the nearest pixel centre where the robot fits") {
  auto map = BoxMap();
  ClearanceMap clearance(map);
  // Far outside the map (east of it): the nearest point with room 0.3 m lies 0.3 m
  // plus half a pixel diagonal inside the east wall, on the point's row clamped in.
  const std::optional<Pose2> room = clearance.NearestRoom(10.0, 3.05, 0.3);
  REQUIRE(room.has_value());
  CHECK(clearance.Fits(room->x, room->y, 0.3));
  CHECK(clearance.At(room->x, room->y) >= 0.3);
  CHECK(room->y == Approx(3.05).margin(0.051));
  // No pixel centre of the box has the room of a 1 m robot.
  CHECK_FALSE(clearance.NearestRoom(0.0, 3.0, 1.0).has_value());
  // A point that has room already is (within a pixel) its own answer.
  const std::optional<Pose2> here = clearance.NearestRoom(0.05, 3.05, 0.3);
  REQUIRE(here.has_value());
  CHECK(std::hypot(here->x - 0.05, here->y - 3.05) < 0.1);
}

TEST_CASE("Fits is exact where the lower bound is not") {
  auto map = BoxMap();
  ClearanceMap clearance(map);
  // 0.25 m west of the single occupied pixel (x from 2.0): the bound says 0.229 m.
  CHECK(clearance.At(1.75, 3.05) < 0.24);
  CHECK(clearance.Fits(1.75, 3.05, 0.24));
  CHECK_FALSE(clearance.Fits(1.75, 3.05, 0.26));
  // Everywhere, for radii about the robot's: a disc fits exactly when it is free
  // pixel by pixel.
  for (double radius : {0.2, 0.26, 0.33}) {
    for (double x = -0.9; x < 2.9; x += 0.037) {
      for (double y = 2.1; y < 3.9; y += 0.041) {
        CHECK(clearance.Fits(x, y, radius) == test::DiscIsFree(*map, x, y, radius));
      }
    }
  }
}

// Returns the distance in metres from the centre of pixel (col, row) to the nearest
// centre of a pixel that is not free, the pixels around the map counting as not
// free: the transform ClearanceMap computes, by brute force.
double BruteForceCentreDistance(const OccupancyMap& map, int col, int row) {
  double best = std::numeric_limits<double>::infinity();
  for (int r = -1; r <= map.height; ++r) {
    for (int c = -1; c <= map.width; ++c) {
      if (map.At(c, r) != CellState::kFree) best = std::min(best, std::hypot(c - col, r - row));
    }
  }
  return best * map.resolution;
}

TEST_CASE("ClearanceMap's distance transform matches brute force on random maps") {
  std::mt19937 rng(7);
  struct Case {
    int width, height, blocked_percent;
  };
  // Wide, tall, one pixel thin, and free everywhere (only the border blocks).
  for (const Case& c : {Case{37, 23, 4}, Case{11, 45, 12}, Case{1, 9, 0}, Case{40, 3, 0},
                        Case{29, 31, 0}, Case{64, 64, 1}}) {
    auto map = std::make_shared<OccupancyMap>();
    map->width = c.width;
    map->height = c.height;
    map->resolution = 0.05;
    map->origin_x = 1.5;
    map->origin_y = -2.0;
    map->cells.resize(static_cast<std::size_t>(c.width) * c.height);
    for (CellState& cell : map->cells) {
      const std::uint32_t draw = rng() % 100;
      cell = draw < static_cast<std::uint32_t>(c.blocked_percent)
                 ? (draw % 2 == 0 ? CellState::kOccupied : CellState::kUnknown)
                 : CellState::kFree;
    }
    ClearanceMap clearance(map);
    for (int row = 0; row < c.height; ++row) {
      for (int col = 0; col < c.width; ++col) {
        const double x = map->origin_x + (col + 0.5) * map->resolution;
        const double y = map->origin_y + (row + 0.5) * map->resolution;
        const double expected = map->At(col, row) != CellState::kFree
                                    ? 0.0
                                    : std::max(0.0, BruteForceCentreDistance(*map, col, row) -
                                                        map->resolution * std::sqrt(0.5));
        INFO("map " << c.width << " x " << c.height << ", pixel " << col << ", " << row);
        CHECK(clearance.At(x, y) == Approx(expected).margin(1e-5));
      }
    }
  }
}

}  // namespace
}  // namespace amloc
