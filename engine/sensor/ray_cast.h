// Ray casting in an occupancy map: the range a beam would measure.
#ifndef AMLOC_ENGINE_SENSOR_RAY_CAST_H_
#define AMLOC_ENGINE_SENSOR_RAY_CAST_H_

#include "engine/map/occupancy_map.h"

namespace amloc {

// Returns the distance from (x, y) (map frame, metres) along heading `angle` to the
// first map pixel that is not free (occupied, unknown or outside the map), or
// `max_range` when there is none within it; 0 when (x, y) itself is not free.
// Exact pixel traversal (Amanatides–Woo), so the result is the distance to the
// boundary of the first blocking pixel.
double CastRay(const OccupancyMap& map, double x, double y, double angle, double max_range);

}  // namespace amloc

#endif  // AMLOC_ENGINE_SENSOR_RAY_CAST_H_
