// Distance from every map pixel to the nearest pixel that is not free, and the
// simulator's collision check (a round robot of radius r fits at a point no
// blocked pixel comes nearer than r to).
#ifndef AMLOC_ENGINE_CONTROL_CLEARANCE_MAP_H_
#define AMLOC_ENGINE_CONTROL_CLEARANCE_MAP_H_

#include <memory>
#include <optional>
#include <vector>

#include "engine/common/pose.h"
#include "engine/map/occupancy_map.h"

namespace amloc {

class ClearanceMap {
 public:
  // Computes the exact Euclidean distance transform of `map` (Felzenszwalb and
  // Huttenlocher 2012) between pixel centres; pixels outside the map count as blocked.
  explicit ClearanceMap(std::shared_ptr<const OccupancyMap> map);

  // Returns a lower bound on the clearance in metres at the world point (x, y): the
  // distance to the nearest point of a blocked pixel is at least the distance between
  // pixel centres minus half a pixel diagonal minus the point's offset from its own
  // pixel centre. 0 where the point's pixel is blocked.
  double At(double x, double y) const;
  // Returns whether a disc of `radius` metres centred at the world point fits:
  // no point of a blocked pixel lies nearer than `radius` (exact; At's lower
  // bound, up to 0.7 pixels short, settles the points well clear of the walls).
  bool Fits(double x, double y, double radius) const;
  // Returns the world point of a non-free pixel nearest to the world point (x, y)
  // when one lies nearer than `reach` metres (exact, pixel by pixel).
  std::optional<Pose2> NearestObstacle(double x, double y, double reach) const;
  // Returns the pixel centre nearest to the world point (x, y) where a robot of
  // `radius` fits (its clearance bound At ≥ radius), or nullopt when none does.
  std::optional<Pose2> NearestRoom(double x, double y, double radius) const;
  // Returns the world point (x, y) in the map's frame (metres from pixel (0, 0)'s corner).
  Pose2 WorldToMap(const Pose2& world) const;
  // Returns a map-frame pose in the world.
  Pose2 MapToWorld(const Pose2& map_pose) const;
  const OccupancyMap& map() const { return *map_; }
  const std::shared_ptr<const OccupancyMap>& shared_map() const { return map_; }

 private:
  std::shared_ptr<const OccupancyMap> map_;
  std::vector<float> distance_;  // metres between pixel centres, row-major
};

}  // namespace amloc

#endif  // AMLOC_ENGINE_CONTROL_CLEARANCE_MAP_H_
