#include "tests/nav/nav_test_world.h"

#include <string>
#include <vector>

#include "tests/support/worlds.h"

namespace amloc::test {

NicheWorld MakeNicheWorld() {
  // Pixels 0.1 m: free x ∈ [0.1, 10.2), y ∈ [0.1, 2.1); the niche adds x ∈ [0.8, 2.0), y ∈
  // [2.1, 2.6).
  auto map = MapFromPixels(103, 28, 0.1, [](int c, int r) {
    const bool corridor = r >= 1 && r <= 20 && c >= 1 && c <= 101;
    const bool niche = r >= 21 && r <= 25 && c >= 8 && c <= 19;
    return corridor || niche ? '.' : '#';
  });
  NicheWorld w;
  w.grid_map = std::make_shared<const GridMap>(MakeGridMap(map, 0.1, 24));
  w.sonar.max_range = 2.0;
  w.model = std::make_shared<const SensorModel>(
      BuildSensorModel(*w.grid_map, MakeSonarRing(w.sonar), BeamModelParams{}));
  w.field = std::make_shared<const OccupancyField>(*w.grid_map, OccupancyFieldParams{});
  w.world = NavWorld{map, w.grid_map, w.model, w.field};
  return w;
}

Belief TwinBelief(const NicheWorld& w) {
  const GridGeometry& g = w.grid_map->geometry;
  Belief belief(g);
  belief.At(0, g.RowOf(1.05), g.ColumnOf(4.05)) = 0.5f;
  belief.At(g.ntheta() / 2, g.RowOf(1.15), g.ColumnOf(6.25)) = 0.5f;
  return belief;
}

}  // namespace amloc::test
