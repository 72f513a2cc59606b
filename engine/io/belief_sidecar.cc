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
  for (auto [key, value] : {std::pair{"origin_x", &origin_x}, std::pair{"origin_y", &origin_y},
                            std::pair{"xy_res", &xy_res}}) {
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
    return e;
  }
  const GridGeometry& g = geometry.value();
  if (j.contains("theta_res")) {
    if (!j["theta_res"].is_number() ||
        std::fabs(j["theta_res"].get<double>() - g.theta_res()) > 1e-9 * g.theta_res()) {
      return MakeError(sidecar, 0, "theta_res",
                       "must be 2*pi/ntheta = " + std::to_string(g.theta_res()));
    }
  }
  return geometry;
}

Result<BeliefMetadata> ReadSidecarMetadata(const Json& j, const std::string& sidecar) {
  BeliefMetadata metadata;
  if (j.contains("map_to_world")) {
    const Json& m = j["map_to_world"];
    for (const char* key : {"x", "y", "yaw"}) {
      if (!m.is_object() || !m.contains(key) || !m[key].is_number()) {
        return MakeError(sidecar, 0, std::string("map_to_world.") + key, "must be a number");
      }
    }
    metadata.map_to_world = {m["x"].get<double>(), m["y"].get<double>(), m["yaw"].get<double>()};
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
  j["version"] = 1;
  j["array"] = std::filesystem::path(npy_path).filename().string();
  j["dtype"] = "float32";
  j["origin_x"] = g.origin_x();
  j["origin_y"] = g.origin_y();
  j["xy_res"] = g.xy_res();
  j["nx"] = g.nx();
  j["ny"] = g.ny();
  j["ntheta"] = g.ntheta();
  j["theta_res"] = g.theta_res();
  j["frame"] =
      "grid (map) frame, metres: cell (ix, iy) covers [origin_x + ix*xy_res, origin_x + "
      "(ix+1)*xy_res) x [origin_y + iy*xy_res, origin_y + (iy+1)*xy_res)";
  j["angle_convention"] =
      "bin k centred at k*2*pi/ntheta radians, counter-clockwise from the grid frame's +x axis";
  j["map_to_world"] = {{"x", metadata.map_to_world.x},
                       {"y", metadata.map_to_world.y},
                       {"yaw", metadata.map_to_world.theta}};
  j["map_file"] = metadata.map_file;
  j["extra"] = metadata.extra;
  return j;
}

}  // namespace amloc
