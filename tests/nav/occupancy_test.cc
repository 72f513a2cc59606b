// P_occ(a) (eq. 7): the map field, and the exact and mixture versions agreeing on
// concentrated beliefs.
#include "engine/nav/occupancy.h"

#include <catch2/catch.hpp>
#include <cmath>
#include <string>
#include <vector>

#include "engine/entropy/gaussian_mixture.h"
#include "tests/support/worlds.h"

namespace amloc {
namespace {

// A 6.0 m × 3.0 m room (0.1 m pixels, one-pixel walls) with a 1.0 × 0.5 m box.
std::shared_ptr<const OccupancyMap> Room() {
  return test::MapFromPixels(60, 30, 0.1, [](int c, int r) {
    const bool wall = r == 0 || r == 29 || c == 0 || c == 59;
    const bool box = c >= 40 && c < 50 && r >= 20 && r < 25;
    return wall || box ? '#' : '.';
  });
}

TEST_CASE("the occupancy field blocks walls and the robot's radius around them") {
  const GridMap grid_map = test::MakeGridMap(Room(), 0.1, 36);
  const OccupancyField field(grid_map, OccupancyFieldParams{0.2, 0.15});
  // The grid is the map (the free box plus one cell): the wall is column 0.
  CHECK(field.At(0.05, 1.5) == 1.0f);  // the wall itself
  CHECK(field.At(0.25, 1.5) == 1.0f);  // clearance 0.1 m < 0.2 m
  CHECK(field.At(1.5, 1.5) == 0.0f);   // the middle of the room
  CHECK(field.At(-1.0, 1.5) == 1.0f);  // outside the grid
  // Cell 3's centre is 0.3 m from the wall's: clearance 0.25 m, 1/3 down the ramp.
  CHECK(field.At(0.35, 1.5) == Approx(2.0 / 3.0).margin(1e-5));
  CHECK(field.At(0.45, 1.5) == 0.0f);  // clearance 0.35 m: the end of the ramp
}

TEST_CASE("P_occ exact and mixture agree on a concentrated belief") {
  const GridMap grid_map = test::MakeGridMap(Room(), 0.1, 36);
  const GridGeometry& g = grid_map.geometry;
  const OccupancyField field(grid_map, OccupancyFieldParams{});
  // Two tight blobs: 70 % at (1.5, 1.5) facing +x, 30 % at (3.0, 1.0) facing +y.
  Belief belief(g);
  const auto blob = [&](double x, double y, int it, double weight) {
    const int cx = g.ColumnOf(x), cy = g.RowOf(y);
    double total = 0;
    for (int dt = -1; dt <= 1; ++dt)
      for (int dy = -2; dy <= 2; ++dy)
        for (int dx = -2; dx <= 2; ++dx)
          total += std::exp(-0.5 * (dx * dx + dy * dy + 4 * dt * dt));
    for (int dt = -1; dt <= 1; ++dt)
      for (int dy = -2; dy <= 2; ++dy)
        for (int dx = -2; dx <= 2; ++dx)
          belief.At((it + dt + g.ntheta()) % g.ntheta(), cy + dy, cx + dx) += static_cast<float>(
              weight * std::exp(-0.5 * (dx * dx + dy * dy + 4 * dt * dt)) / total);
  };
  blob(1.5, 1.5, 0, 0.7);
  blob(3.0, 1.0, 9, 0.3);
  const TargetGrid targets(0.2, 4.0);
  const std::vector<float> exact =
      ExpectedOccupancy(SignificantBeliefPoses(belief, SignificantMassParams{}), field, targets);
  MixtureParams params;
  params.threshold = 0.01;
  const std::vector<GaussianComponent> mixture = FitGaussianMixture(belief, params);
  REQUIRE(mixture.size() == 2);
  const std::vector<float> fast = ExpectedOccupancy(MixturePoses(mixture, true), field, targets);
  double sum = 0, worst = 0;
  for (std::size_t i = 0; i < exact.size(); ++i) {
    sum += std::fabs(exact[i] - fast[i]);
    worst = std::max(worst, static_cast<double>(std::fabs(exact[i] - fast[i])));
  }
  CHECK(sum / exact.size() < 0.03);
  CHECK(worst < 0.5);  // only along the edges of walls
  // Hand-checked points: 1.3 m ahead of the 70 % blob is free, as is the 30 % blob's
  // (it faces +y from (3.0, 1.0): 1.3 m ahead is (3.0, 2.3), free); 1.7 m to the left of
  // the first is the north wall's clearance zone, and the second's left is free.
  const int c = targets.center();
  CHECK(exact[targets.Index(c + 6, c)] < 0.05);  // 1.2 m ahead
  CHECK(fast[targets.Index(c + 6, c)] < 0.05);
  CHECK(exact[targets.Index(c, c - 8)] > 0.6);  // 1.6 m right: 70 % hits the south wall
  CHECK(fast[targets.Index(c, c - 8)] > 0.6);
  // The mixture's share of the far target matches the 30 % hypothesis landing in the box.
  CHECK(std::fabs(exact[targets.Index(c + 10, c + 5)] - fast[targets.Index(c + 10, c + 5)]) < 0.1);
}

}  // namespace
}  // namespace amloc
