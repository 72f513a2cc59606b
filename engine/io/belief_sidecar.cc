#include "engine/io/belief_sidecar.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <utility>

namespace amloc {
namespace {

using Json = nlohmann::json;

// Reads a required number field of the sidecar.
Result<double> NumberField(const Json& j, const std::string& key, const std::string& file) {
  if (!j.contains(key)) return MakeError(file, 0, key, "missing");
  if (!j[key].is_number()) return MakeError(file, 0, key, "must be a number");
  return j[key].get<double>();
}

// Reads a required positive integer field of the sidecar.
Result<int> IntField(const Json& j, const std::string& key, const std::string& file) {
  if (!j.contains(key)) return MakeError(file, 0, key, "missing");
  if (!j[key].is_number_integer() || j[key].get<long long>() <= 0 ||
      j[key].get<long long>() > std::numeric_limits<int>::max()) {
    return MakeError(file, 0, key, "must be a positive integer");
  }
  return static_cast<int>(j[key].get<long long>());
}

// The sidecar's key for a quantity with a unit: `key` (e.g. "xy_res_m"), or
// `version1_key` ("xy_res") in a file written before the keys carried units.
const char* Key(const Json& j, const char* key, const char* version1_key) {
  return !j.contains(key) && j.contains(version1_key) ? version1_key : key;
}

}  // namespace

Result<Json> ReadSidecar(const std::string& sidecar, const std::string& format) {
  std::ifstream in(sidecar);
  if (!in) return MakeError(sidecar, 0, "", "cannot open the belief's JSON sidecar");
  std::stringstream text;
  text << in.rdbuf();
  Json j = Json::parse(text.str(), nullptr, /*allow_exceptions=*/false);
  if (j.is_discarded()) return MakeError(sidecar, 0, "", "not valid JSON");
  if (!j.is_object()) return MakeError(sidecar, 0, "", "must hold a JSON object");
  if (j.contains("format") && j["format"] != format) {
    return MakeError(sidecar, 0, "format", "expected \"" + format + "\"");
  }
  return j;
}

Result<GridGeometry> ReadSidecarGeometry(const Json& j, const std::string& sidecar,
                                         double max_cells) {
  double origin_x = 0, origin_y = 0, xy_res = 0;
  int nx = 0, ny = 0, ntheta = 0;
  for (auto [key, value] : {std::pair{Key(j, "origin_x_m", "origin_x"), &origin_x},
                            std::pair{Key(j, "origin_y_m", "origin_y"), &origin_y},
                            std::pair{Key(j, "xy_res_m", "xy_res"), &xy_res}}) {
    Result<double> read = NumberField(j, key, sidecar);
    if (!read.ok()) return read.error();
    *value = read.value();
  }
  for (auto [key, value] :
       {std::pair{"nx", &nx}, std::pair{"ny", &ny}, std::pair{"ntheta", &ntheta}}) {
    Result<int> read = IntField(j, key, sidecar);
    if (!read.ok()) return read.error();
    *value = read.value();
  }
  Result<GridGeometry> geometry =
      GridGeometry::Create(origin_x, origin_y, xy_res, nx, ny, ntheta, max_cells);
  if (!geometry.ok()) {
    Error e = geometry.error();
    e.file = sidecar;
    if (e.field == "xy_res") e.field = Key(j, "xy_res_m", "xy_res");
    return e;
  }
  const GridGeometry& g = geometry.value();
  const char* theta_res = Key(j, "theta_res_rad", "theta_res");
  if (j.contains(theta_res)) {
    if (!j[theta_res].is_number() ||
        std::fabs(j[theta_res].get<double>() - g.theta_res()) > 1e-9 * g.theta_res()) {
      return MakeError(sidecar, 0, theta_res,
                       "must be 2*pi/ntheta = " + std::to_string(g.theta_res()));
    }
  }
  return geometry;
}

Result<BeliefMetadata> ReadSidecarMetadata(const Json& j, const std::string& sidecar) {
  BeliefMetadata metadata;
  if (j.contains("map_to_world")) {
    const Json& m = j["map_to_world"];
    double pose[3] = {0, 0, 0};
    const char* keys[3] = {"x_m", "y_m", "yaw_rad"};
    const char* version1_keys[3] = {"x", "y", "yaw"};
    for (int i = 0; i < 3; ++i) {
      const char* key = m.is_object() ? Key(m, keys[i], version1_keys[i]) : keys[i];
      if (!m.is_object() || !m.contains(key) || !m[key].is_number()) {
        return MakeError(sidecar, 0, std::string("map_to_world.") + key, "must be a number");
      }
      pose[i] = m[key].get<double>();
    }
    metadata.map_to_world = {pose[0], pose[1], pose[2]};
  }
  if (j.contains("map_file")) {
    if (!j["map_file"].is_string()) return MakeError(sidecar, 0, "map_file", "must be a string");
    metadata.map_file = j["map_file"].get<std::string>();
  }
  if (j.contains("extra")) {
    if (!j["extra"].is_object()) return MakeError(sidecar, 0, "extra", "must be a JSON object");
    metadata.extra = j["extra"];
  }
  return metadata;
}

Json SidecarJson(const std::string& format, const std::string& npy_path, const GridGeometry& g,
                 const BeliefMetadata& metadata) {
  Json j;
  j["format"] = format;
  j["version"] = 2;
  j["array"] = std::filesystem::path(npy_path).filename().string();
  j["dtype"] = "float32";
  j["origin_x_m"] = g.origin_x();
  j["origin_y_m"] = g.origin_y();
  j["xy_res_m"] = g.xy_res();
  j["nx"] = g.nx();
  j["ny"] = g.ny();
  j["ntheta"] = g.ntheta();
  j["theta_res_rad"] = g.theta_res();
  j["frame"] =
      "grid (map) frame, metres: cell (ix, iy) covers [origin_x_m + ix*xy_res_m, origin_x_m + "
      "(ix+1)*xy_res_m) x [origin_y_m + iy*xy_res_m, origin_y_m + (iy+1)*xy_res_m); "
      "map_to_world places the grid frame in the map's world frame";
  j["angle_convention"] =
      "bin k centred at k*2*pi/ntheta radians, counter-clockwise from the grid frame's +x axis";
  j["map_to_world"] = {{"x_m", metadata.map_to_world.x},
                       {"y_m", metadata.map_to_world.y},
                       {"yaw_rad", metadata.map_to_world.theta}};
  j["map_file"] = metadata.map_file;
  j["extra"] = metadata.extra;
  return j;
}

}  // namespace amloc
