#include "engine/control/controller.h"

#include <algorithm>
#include <cmath>

#include "engine/sensor/ray_cast.h"

namespace amloc {

double ControlContext::FreeDistance(double relative_angle, double max_distance) const {
  const OccupancyMap& map = clearance->map();
  const double angle = truth.theta + relative_angle;
  const double c = std::cos(angle), s = std::sin(angle);
  double best = max_distance;
  // Three parallel rays: the centre line and the disc's two edges.
  for (double offset : {-robot->radius, 0.0, robot->radius}) {
    const Pose2 origin =
        clearance->WorldToMap(Pose2{truth.x - s * offset, truth.y + c * offset, angle});
    const double reach = max_distance + robot->radius;
    const double hit = CastRay(map, origin.x, origin.y, origin.theta, reach);
    best = std::min(best, hit - (offset == 0.0 ? robot->radius : 0.0));
  }
  return std::max(0.0, best);
}

}  // namespace amloc
