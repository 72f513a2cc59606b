// Helpers shared by the simulator tests: the repository's maps and runs collected in memory.
#ifndef AMLOC_TESTS_SIM_SIM_TEST_UTIL_H_
#define AMLOC_TESTS_SIM_SIM_TEST_UTIL_H_

#include <catch2/catch.hpp>
#include <memory>
#include <string>
#include <vector>

#include "engine/map/map_loader.h"
#include "engine/sim/robot_simulator.h"
#include "engine/sim/sim_log.h"

namespace amloc::test {

// Returns the map maps/NAME.yaml of the repository.
inline std::shared_ptr<const OccupancyMap> RepoMap(const std::string& name) {
  Result<OccupancyMap> map = LoadMap(std::string(AMLOC_MAPS_DIR) + "/" + name + ".yaml");
  REQUIRE(map.ok());
  return std::make_shared<OccupancyMap>(std::move(map).value());
}

// Runs `sim` for `seconds` and returns every line it wrote (header included).
inline std::vector<std::string> RunFor(RobotSimulator& sim, double seconds) {
  std::vector<std::string> lines = SimLogHeaderLines(sim);
  while (sim.time() < seconds - 1e-9) AppendSimLogLines(sim.Step(), sim, lines);
  return lines;
}

// Returns whether a disc of `radius` around world (x, y) covers only free pixels
// (checked pixel by pixel, independently of the simulator's clearance map).
inline bool DiscIsFree(const OccupancyMap& map, double x, double y, double radius) {
  const double mx = x - map.origin_x, my = y - map.origin_y;  // maps here have yaw 0
  const double res = map.resolution;
  const int c0 = static_cast<int>(std::floor((mx - radius) / res));
  const int c1 = static_cast<int>(std::floor((mx + radius) / res));
  const int r0 = static_cast<int>(std::floor((my - radius) / res));
  const int r1 = static_cast<int>(std::floor((my + radius) / res));
  for (int r = r0; r <= r1; ++r) {
    for (int c = c0; c <= c1; ++c) {
      // Nearest point of pixel (c, r) to the centre.
      const double nx = std::clamp(mx, c * res, (c + 1) * res);
      const double ny = std::clamp(my, r * res, (r + 1) * res);
      if (std::hypot(nx - mx, ny - my) < radius && map.At(c, r) != CellState::kFree) return false;
    }
  }
  return true;
}

}  // namespace amloc::test

#endif  // AMLOC_TESTS_SIM_SIM_TEST_UTIL_H_
