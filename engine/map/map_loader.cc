// Choosing a map loader by file extension.
#include "engine/map/map_loader.h"

#include <algorithm>
#include <cctype>
#include <string>

namespace amloc {
namespace {

bool EndsWith(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() &&
         s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

}  // namespace

Result<OccupancyMap> LoadMap(const std::string& path) {
  std::string lower = path;
  std::transform(lower.begin(), lower.end(), lower.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (EndsWith(lower, ".yaml") || EndsWith(lower, ".yml")) return LoadRosMap(path);
  if (EndsWith(lower, ".dat") || EndsWith(lower, ".dat.gz")) return LoadWeanMap(path);
  return MakeError(path, 0, "",
                   "unknown map format: expected a ROS map_server .yaml/.yml or a Wean .dat[.gz]");
}

}  // namespace amloc
