// Simulated range sensors: the true range of a sonar cone or a laser ray from the
// true pose, and the noise of real sensors on top of it.
#ifndef AMLOC_ENGINE_SIM_RANGE_SIM_H_
#define AMLOC_ENGINE_SIM_RANGE_SIM_H_

#include <vector>

#include "engine/common/pose.h"
#include "engine/map/occupancy_map.h"
#include "engine/sensor/sensor_rig.h"
#include "engine/sim/sim_random.h"

namespace amloc {

// Range noise: each reading is one of a correct echo (Gaussian about the true
// range), a missed echo (it bounced away: reads the maximum range), a short
// reading (crosstalk, an unmapped obstacle: exponential below the true range) or a
// random reading (uniform over [0, max]). The probabilities of the last three are
// given; a correct echo takes the rest.
struct RangeNoise {
  double range_sigma = 0;        // metres, standard deviation of a correct echo
  double range_sigma_per_m = 0;  // metres added to it per metre of range
  double miss_prob = 0;          // reads max_range
  double short_prob = 0;         // exponential below the true range
  double short_lambda = 0.5;     // 1/metres, rate of the short readings
  double random_prob = 0;        // uniform in [0, max_range]
  double min_range = 0;          // metres: no reading is shorter

  // Returns a sonar's noise: specular misses, crosstalk and a ring-down of 5 cm.
  static RangeNoise Sonar() { return RangeNoise{0.03, 0.01, 0.05, 0.03, 0.5, 0.02, 0.05}; }
  // Returns a laser's noise: a tight echo, rare maximum and random readings.
  static RangeNoise Laser() { return RangeNoise{0.01, 0, 0.005, 0, 0.5, 0.005, 0}; }
  // Returns a model without noise (every reading is the true range).
  static RangeNoise None() { return RangeNoise{}; }
};

// Returns the true range a sonar at `sensor` (its world pose, axis along theta)
// reads: the minimum of CastRay over rays spread evenly across the cone
// [−cone/2, +cone/2], at most `max_ray_spacing` radians apart, all from the
// sensor's own origin. `max_range` when nothing is in reach.
double TrueSonarRange(const OccupancyMap& map, const Pose2& sensor, double cone_width,
                      double max_range, double max_ray_spacing = DegreesToRadians(1.0));

// Returns `true_range` with `noise` drawn from `rng` (ranges in [min_range, max_range]).
double NoisyRange(double true_range, double max_range, const RangeNoise& noise, SimRandom& rng);

// Returns the world pose of a sensor mounted at `mount` (robot frame) on a robot at `robot`.
inline Pose2 SensorWorldPose(const Pose2& robot, const Pose2& mount) {
  return Compose(robot, mount);
}

}  // namespace amloc

#endif  // AMLOC_ENGINE_SIM_RANGE_SIM_H_
