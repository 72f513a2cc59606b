#include "engine/sim/range_sim.h"

#include <algorithm>
#include <cmath>

#include "engine/sensor/ray_cast.h"

namespace amloc {

double TrueSonarRange(const OccupancyMap& map, const Pose2& sensor, double cone_width,
                      double max_range, double max_ray_spacing) {
  // CastRay works in the map frame (metres from pixel (0, 0)'s lower-left corner).
  const double c = std::cos(map.origin_yaw), s = std::sin(map.origin_yaw);
  const double dx = sensor.x - map.origin_x, dy = sensor.y - map.origin_y;
  const double mx = c * dx + s * dy, my = -s * dx + c * dy;
  const double axis = sensor.theta - map.origin_yaw;
  if (!(cone_width > 0)) return CastRay(map, mx, my, axis, max_range);
  const int intervals =
      std::max(1, static_cast<int>(std::ceil(cone_width / max_ray_spacing - 1e-9)));
  double range = max_range;
  for (int i = 0; i <= intervals; ++i) {
    const double angle = axis - cone_width / 2 + cone_width * i / intervals;
    range = std::min(range, CastRay(map, mx, my, angle, max_range));
  }
  return range;
}

double NoisyRange(double true_range, double max_range, const RangeNoise& noise, SimRandom& rng) {
  const double u = rng.Uniform();
  double reading;
  if (u < noise.miss_prob) {
    reading = max_range;
  } else if (u < noise.miss_prob + noise.short_prob) {
    reading = rng.TruncatedExponential(noise.short_lambda, true_range);
  } else if (u < noise.miss_prob + noise.short_prob + noise.random_prob) {
    reading = rng.Uniform(0, max_range);
  } else if (true_range >= max_range) {
    reading = max_range;  // nothing in reach: no echo
  } else {
    reading = true_range + rng.Gaussian(noise.range_sigma + noise.range_sigma_per_m * true_range);
  }
  return std::clamp(reading, noise.min_range, max_range);
}

}  // namespace amloc
