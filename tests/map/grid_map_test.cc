// Resampling maps to the position grid, and the grid ↔ world transforms.
#include "engine/map/grid_map.h"

#include <catch2/catch.hpp>
#include <memory>
#include <string>
#include <vector>

#include "engine/map/map_loader.h"
#include "tests/map/test_files.h"
#include "tests/support/worlds.h"

namespace amloc {
namespace {

using test::MakeGridMap;
using test::MapFromRows;

// Returns the free mask as strings, top row (highest iy) first.
std::vector<std::string> FreeRows(const GridMap& g) {
  std::vector<std::string> out;
  for (int iy = g.geometry.ny() - 1; iy >= 0; --iy) {
    std::string s;
    for (int ix = 0; ix < g.geometry.nx(); ++ix) s += g.IsFree(ix, iy) ? '.' : 'x';
    out.push_back(s);
  }
  return out;
}

TEST_CASE("Grid map at the map's resolution: one cell per pixel plus a border", "[map][grid]") {
  const auto map = MapFromRows({"????",  //
                                "?..#",  //
                                "?.#.",  //
                                "????"},
                               0.1);
  const GridMap g = MakeGridMap(map, 0.1, 36);
  // Free pixels span columns 1..3, rows 1..2; one border cell each side.
  CHECK(g.geometry.nx() == 5);
  CHECK(g.geometry.ny() == 4);
  CHECK(g.geometry.origin_x() == Approx(0.0).margin(1e-12));
  CHECK(g.geometry.origin_y() == Approx(0.0).margin(1e-12));
  CHECK(g.geometry.ntheta() == 36);
  CHECK(FreeRows(g) == std::vector<std::string>{"xxxxx",  //
                                                "x..xx",  //
                                                "x.x.x",  //
                                                "xxxxx"});
  CHECK(g.free_cells == 4);
  CHECK(g.map == map);
  CHECK(g.free.size() == g.geometry.row_stride() * 4);
  for (int iy = 0; iy < 4; ++iy) {
    for (std::size_t ix = 5; ix < g.geometry.row_stride(); ++ix) {
      CHECK(g.free[iy * g.geometry.row_stride() + ix] == 0);  // padding
    }
  }
  CHECK_FALSE(g.IsFree(-1, 1));
  CHECK_FALSE(g.IsFree(1, 4));
}

TEST_CASE("Grid map: the box may extend past the map edge", "[map][grid]") {
  const auto map = MapFromRows({"..", ".."}, 0.5);
  const Result<GridMap> r = BuildGridMap(map, 0.5, 1);
  REQUIRE(r.ok());
  CHECK(r.value().geometry.origin_x() == Approx(-0.5));
  CHECK(r.value().geometry.origin_y() == Approx(-0.5));
  CHECK(FreeRows(r.value()) == std::vector<std::string>{"xxxx", "x..x", "x..x", "xxxx"});
}

TEST_CASE("Grid map coarser than the map: free only when every pixel is free", "[map][grid]") {
  // 8 x 6 pixels of 0.1 m; cells of 0.2 m hold 2 x 2 pixels.
  const auto map = MapFromRows({"########",  //
                                "#......#",  //
                                "#..?...#",  //
                                "#......#",  //
                                "#.....##",  //
                                "########"},
                               0.1);
  const GridMap g = MakeGridMap(map, 0.2, 4);
  // Free pixels: columns 1..6, rows 1..4 → x ∈ [0.1, 0.7) → cells [0, 4) → with
  // border cells -1..4: origin -0.2, nx 6; y ∈ [0.1, 0.5) → cells 0..2, border → ny 5.
  CHECK(g.geometry.origin_x() == Approx(-0.2));
  CHECK(g.geometry.origin_y() == Approx(-0.2));
  CHECK(g.geometry.nx() == 6);
  CHECK(g.geometry.ny() == 5);
  // Only cells entirely inside the free region: (pixel cols 2-3 | 4-5) × (rows 2-3).
  // Pixel (3, 3) is unknown, so the cell over cols 2-3, rows 2-3 is not free.
  CHECK(FreeRows(g) == std::vector<std::string>{"xxxxxx",  //
                                                "xxxxxx",  //
                                                "xxx.xx",  //
                                                "xxxxxx",  //
                                                "xxxxxx"});
  CHECK(g.free_cells == 1);
}

TEST_CASE("Grid map: cells that straddle pixels need all of them free", "[map][grid]") {
  // One row of free pixels 0.1 m wide except pixel 4 occupied; cells of 0.15 m.
  const auto map = MapFromRows({"##########",  //
                                "#...#....#",  //
                                "#...#....#",  //
                                "##########"},
                               0.1);
  const GridMap g = MakeGridMap(map, 0.15, 1);
  // Origin snapped to a multiple of 0.15 below the box start (x 0.1 → cell 0, minus border).
  CHECK(g.geometry.origin_x() == Approx(-0.15));
  const double x0 = g.geometry.origin_x();
  // Check each cell against a direct evaluation of "every overlapped pixel free".
  for (int iy = 0; iy < g.geometry.ny(); ++iy) {
    for (int ix = 0; ix < g.geometry.nx(); ++ix) {
      const double xa = x0 + ix * 0.15, xb = xa + 0.15;
      const double ya = g.geometry.origin_y() + iy * 0.15, yb = ya + 0.15;
      bool all_free = true;
      for (int row = -2; row < 6; ++row) {
        for (int col = -2; col < 12; ++col) {
          const double pa = col * 0.1, pb = pa + 0.1, qa = row * 0.1, qb = qa + 0.1;
          const bool overlaps =
              pb > xa + 1e-9 && pa < xb - 1e-9 && qb > ya + 1e-9 && qa < yb - 1e-9;
          if (overlaps && map->At(col, row) != CellState::kFree) all_free = false;
        }
      }
      INFO("cell " << ix << ", " << iy);
      CHECK(g.IsFree(ix, iy) == all_free);
    }
  }
  // Cell 1 covers x [0, 0.15): pixel 0 is occupied. Cell 2 covers [0.15, 0.30): pixels 1, 2.
  // Row 2 covers y [0.15, 0.30): pixel rows 1 and 2 (row 1 would include pixel row 0).
  CHECK_FALSE(g.IsFree(1, 2));
  CHECK(g.IsFree(2, 2));
  CHECK_FALSE(g.IsFree(2, 1));
  // Cell 3 covers [0.30, 0.45): pixels 3 and 4 (occupied).
  CHECK_FALSE(g.IsFree(3, 2));
}

TEST_CASE("Grid map finer than the map: cells take their pixel's state", "[map][grid]") {
  const auto map = MapFromRows({"#?#",  //
                                "#.#",  //
                                "###"},
                               0.2);
  const GridMap g = MakeGridMap(map, 0.05, 8);
  // The one free pixel covers [0.2, 0.4)²: 4 x 4 cells, plus the border.
  CHECK(g.geometry.origin_x() == Approx(0.15));
  CHECK(g.geometry.origin_y() == Approx(0.15));
  CHECK(g.geometry.nx() == 6);
  CHECK(g.geometry.ny() == 6);
  CHECK(g.free_cells == 16);
  for (int iy = 1; iy <= 4; ++iy) {
    for (int ix = 1; ix <= 4; ++ix) CHECK(g.IsFree(ix, iy));
  }
  CHECK_FALSE(g.IsFree(0, 2));
  CHECK_FALSE(g.IsFree(2, 5));
}

TEST_CASE("Grid map from the Wean crop matches its free pixels", "[map][grid][wean]") {
  const Result<OccupancyMap> loaded = LoadWeanMap(test::MapFixture("wean_crop.dat"));
  REQUIRE(loaded.ok());
  auto map = std::make_shared<const OccupancyMap>(loaded.value());
  std::size_t free_pixels = 0;
  for (CellState s : map->cells) free_pixels += s == CellState::kFree;
  const Result<GridMap> r = BuildGridMap(map, 0.1, 360);
  REQUIRE(r.ok());
  CHECK(r.value().free_cells == free_pixels);
  for (int row = 0; row < map->height; ++row) {
    for (int col = 0; col < map->width; ++col) {
      const Pose2 p{(col + 0.5) * 0.1, (row + 0.5) * 0.1, 0};
      const int ix = r.value().geometry.ColumnOf(p.x), iy = r.value().geometry.RowOf(p.y);
      CHECK(r.value().IsFree(ix, iy) == (map->At(col, row) == CellState::kFree));
    }
  }
}

TEST_CASE("Grid map errors", "[map][grid][errors]") {
  const auto blocked = MapFromRows({"#?", "?#"}, 0.1);
  const Result<GridMap> none = BuildGridMap(blocked, 0.1, 36);
  REQUIRE_FALSE(none.ok());
  CHECK(none.error().message.find("no free pixel") != std::string::npos);

  const auto open = MapFromRows({".."}, 0.1);
  for (double res : {0.0, -0.1, std::nan("")}) {
    const Result<GridMap> bad = BuildGridMap(open, res, 36);
    REQUIRE_FALSE(bad.ok());
    CHECK(bad.error().field == "xy_res");
  }
  const Result<GridMap> angles = BuildGridMap(open, 0.1, 0);
  REQUIRE_FALSE(angles.ok());
  CHECK(angles.error().field == "angles");  // GridGeometry's error, passed through
  const Result<GridMap> huge = BuildGridMap(open, 1e-9, 360);
  REQUIRE_FALSE(huge.ok());
  CHECK(BuildGridMap(nullptr, 0.1, 36).ok() == false);
}

TEST_CASE("Grid ↔ world transforms with a rotated map origin", "[map][grid]") {
  auto map = std::make_shared<OccupancyMap>(*MapFromRows({"..", ".."}, 1.0));
  map->origin_x = 2.0;
  map->origin_y = 3.0;
  map->origin_yaw = kPi / 2;
  const GridMap g = MakeGridMap(map, 0.5, 4);
  CHECK(g.map_to_world.x == 2.0);
  CHECK(g.map_to_world.y == 3.0);
  CHECK(g.map_to_world.theta == Approx(kPi / 2));
  // Map-frame (1, 0) facing +x is world (2, 4) facing +y.
  const Pose2 w = g.GridToWorld({1.0, 0.0, 0.0});
  CHECK(w.x == Approx(2.0));
  CHECK(w.y == Approx(4.0));
  CHECK(w.theta == Approx(kPi / 2));
  const Pose2 back = g.WorldToGrid({2.0, 4.0, kPi / 2});
  CHECK(back.x == Approx(1.0));
  CHECK(back.y == Approx(0.0).margin(1e-12));
  CHECK(back.theta == Approx(0.0).margin(1e-12));
  // Round trips at a general yaw.
  map->origin_yaw = 0.7;
  const Result<GridMap> r2 = BuildGridMap(map, 0.5, 4);
  REQUIRE(r2.ok());
  for (const Pose2& p : {Pose2{0.3, -1.2, 2.0}, Pose2{5.0, 7.0, -3.0}, Pose2{0, 0, 0}}) {
    const Pose2 q = r2.value().WorldToGrid(r2.value().GridToWorld(p));
    CHECK(q.x == Approx(p.x).margin(1e-12));
    CHECK(q.y == Approx(p.y).margin(1e-12));
    CHECK(HeadingDistance(q, p) == Approx(0.0).margin(1e-12));
    // The world position is origin + R(yaw)·p.
    const Pose2 w2 = r2.value().GridToWorld(p);
    CHECK(w2.x == Approx(2.0 + std::cos(0.7) * p.x - std::sin(0.7) * p.y));
    CHECK(w2.y == Approx(3.0 + std::sin(0.7) * p.x + std::cos(0.7) * p.y));
  }
}

}  // namespace
}  // namespace amloc
