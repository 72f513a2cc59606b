// Costs by eq. 8 on a hand-made P_occ: a wall with a gap.
#include "engine/nav/path_cost.h"

#include <catch2/catch.hpp>
#include <cmath>
#include <vector>

namespace amloc {
namespace {

// An 11 × 11 target grid 1 m apart; a wall 2 m ahead (ia = 7) across every
// column but a gap 3 m to the left (il = 8).
struct WallWithGap {
  TargetGrid targets{1.0, 5.0};
  std::vector<float> occupancy;
  WallWithGap() : occupancy(targets.size(), 0.0f) {
    for (int il = 0; il < targets.n(); ++il) {
      if (il != 8) occupancy[targets.Index(7, il)] = 1.0f;
    }
  }
};

TEST_CASE("value iteration on a wall with a gap gives octile costs through the gap") {
  const WallWithGap w;
  PathCostParams params;
  params.travel_cost_per_m = 1.0;
  params.occupancy_cost_per_m = 0.0;
  params.blocked_occupancy = 0.9;
  const std::vector<float> v = ComputePathCosts(w.occupancy, w.targets, params);
  const TargetGrid& t = w.targets;
  REQUIRE(t.n() == 11);
  const double octile_23 = 3 + (std::sqrt(2.0) - 1) * 2;  // 2 diagonal + 1 straight step
  CHECK(v[t.Index(5, 5)] == 0.0f);
  CHECK(v[t.Index(6, 5)] == Approx(1.0));
  CHECK(v[t.Index(7, 8)] == Approx(octile_23));                    // the gap itself
  CHECK(v[t.Index(9, 5)] == Approx(2 * octile_23).epsilon(1e-6));  // 4 m ahead, behind the wall
  CHECK(std::isinf(v[t.Index(7, 5)]));                             // the wall is never entered
  // Plain value iteration (sweeps of eq. 8) converges to the same fixed point.
  int sweeps = 0;
  const std::vector<float> vi =
      ComputePathCostsByValueIteration(w.occupancy, t, params, 1e-9, &sweeps);
  CHECK(sweeps > 1);
  for (std::size_t i = 0; i < v.size(); ++i) {
    if (std::isinf(v[i])) {
      CHECK(std::isinf(vi[i]));
    } else {
      CHECK(vi[i] == Approx(v[i]).epsilon(1e-6));
    }
  }
  // Hill-climbing from behind the wall goes through the gap.
  const std::vector<TargetIndex> path = HillClimbPath(v, w.occupancy, t, params, 9, 5);
  REQUIRE(path.size() >= 3);
  CHECK(path.front().ia == 5);
  CHECK(path.front().il == 5);
  CHECK(path.back().ia == 9);
  CHECK(path.back().il == 5);
  bool through_gap = false;
  for (const TargetIndex& p : path) {
    CHECK(w.occupancy[t.Index(p.ia, p.il)] < 0.5f);
    through_gap = through_gap || (p.ia == 7 && p.il == 8);
  }
  CHECK(through_gap);
}

TEST_CASE("eq. 8's occupancy cost: uncertain points cost P_occ per point crossed") {
  // With occupancy_cost_per_m = 1/spacing and no travel cost, v is the sum of
  // P_occ over the points entered (the paper's v(a) = P_occ(a) + min v(b)).
  TargetGrid t(0.5, 2.0);  // 9 × 9
  std::vector<float> occ(t.size(), 0.4f);
  PathCostParams params;
  params.travel_cost_per_m = 0;
  params.occupancy_cost_per_m = 1 / 0.5;
  const std::vector<float> v = ComputePathCosts(occ, t, params);
  CHECK(v[t.Index(t.center() + 3, t.center())] == Approx(3 * 0.4));
  // A diagonal step is √2 spacings long, so costs √2·P_occ.
  CHECK(v[t.Index(t.center() + 2, t.center() + 2)] == Approx(2 * std::sqrt(2.0) * 0.4));
}

}  // namespace
}  // namespace amloc
