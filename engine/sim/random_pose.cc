#include "engine/sim/random_pose.h"

namespace amloc {

Result<Pose2> RandomFreePose(const ClearanceMap& map, double clearance, SimRandom& rng) {
  const OccupancyMap& m = map.map();
  for (int i = 0; i < 100000; ++i) {
    const Pose2 local{rng.Uniform(0, m.width * m.resolution),
                      rng.Uniform(0, m.height * m.resolution), rng.Uniform(-kPi, kPi)};
    const Pose2 world = map.MapToWorld(local);
    if (map.Fits(world.x, world.y, clearance)) return world;
  }
  return MakeError(m.source, 0, "start", "found no free pose with room for the robot");
}

}  // namespace amloc
