// The niche corridor shared by the navigation tests: 10 m × 2 m, closed at both
// ends, symmetric under a half turn about (5.15, 1.1) except for a 1.2 m × 0.5 m niche
// in the north wall at x ∈ [0.8, 2.0]; the B21 ring with 2 m sonars.
#ifndef AMLOC_TESTS_NAV_NAV_TEST_WORLD_H_
#define AMLOC_TESTS_NAV_NAV_TEST_WORLD_H_

#include <memory>

#include "engine/app/navigate_run.h"

namespace amloc::test {

struct NicheWorld {
  NavWorld world;
  std::shared_ptr<const GridMap> grid_map;
  std::shared_ptr<const SensorModel> model;
  std::shared_ptr<const OccupancyField> field;
  SonarRingSpec sonar;
};

// Returns the world on a 0.1 m, 24-heading grid.
NicheWorld MakeNicheWorld();

// Returns the belief split evenly between A = (4.05, 1.05) facing +x and its twin
// B = (6.25, 1.15) facing −x under the half turn (map frame), one cell each.
Belief TwinBelief(const NicheWorld& w);

}  // namespace amloc::test

#endif  // AMLOC_TESTS_NAV_NAV_TEST_WORLD_H_
