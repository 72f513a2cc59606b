// Loading maps: ROS map_server YAML + PGM/PNG, and the CMU Wean Hall .dat map.
#ifndef AMLOC_ENGINE_MAP_MAP_LOADER_H_
#define AMLOC_ENGINE_MAP_MAP_LOADER_H_

#include <string>

#include "engine/common/status.h"
#include "engine/map/occupancy_map.h"

namespace amloc {

// Returns the map described by a ROS map_server YAML file (every field: image
// relative to the YAML's folder, resolution, origin [x, y, yaw], negate,
// occupied_thresh, free_thresh, mode trinary|scale|raw), or an error naming the
// file, line and field at fault.
Result<OccupancyMap> LoadRosMap(const std::string& yaml_path);

// Returns the CMU Wean Hall map (.dat or .dat.gz: a 7-line header, then rows of
// probabilities that a cell is free, −1 unknown).
Result<OccupancyMap> LoadWeanMap(const std::string& dat_path);

// Returns the map at `path`, choosing the loader by extension (.yaml/.yml or .dat[.gz]).
Result<OccupancyMap> LoadMap(const std::string& path);

}  // namespace amloc

#endif  // AMLOC_ENGINE_MAP_MAP_LOADER_H_
