#include "engine/io/belief_io.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <utility>

#include "engine/io/atomic_file.h"
#include "engine/io/npy.h"

namespace amloc {

namespace {

constexpr char kFormat[] = "amloc-belief";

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

// The geometry fields of a sidecar, in the order they are checked.
struct GeometryFields {
  double origin_x = 0, origin_y = 0, xy_res = 0;
  int nx = 0, ny = 0, ntheta = 0;
};

// Reads the geometry fields; the error names the first one missing or malformed.
Result<GeometryFields> ReadGeometryFields(const Json& j, const std::string& file) {
  GeometryFields g;
  for (auto [key, value] : {std::pair{"origin_x", &g.origin_x}, std::pair{"origin_y", &g.origin_y},
                            std::pair{"xy_res", &g.xy_res}}) {
    Result<double> read = NumberField(j, key, file);
    if (!read.ok()) return read.error();
    *value = read.value();
  }
  for (auto [key, value] :
       {std::pair{"nx", &g.nx}, std::pair{"ny", &g.ny}, std::pair{"ntheta", &g.ntheta}}) {
    Result<int> read = IntField(j, key, file);
    if (!read.ok()) return read.error();
    *value = read.value();
  }
  return g;
}

}  // namespace

std::string BeliefSidecarPath(const std::string& npy_path) {
  return std::filesystem::path(npy_path).replace_extension(".json").string();
}

Status SaveBelief(const std::string& npy_path, const Belief& belief,
                  const BeliefMetadata& metadata) {
  const GridGeometry& g = belief.geometry();
  const std::string sidecar = BeliefSidecarPath(npy_path);
  if (!metadata.extra.is_object()) {
    return MakeError(sidecar, 0, "extra", "free-form metadata must be a JSON object");
  }
  if (g.cells() == 0) return MakeError(npy_path, 0, "", "empty belief");
  Status s = WriteNpyRows(npy_path, belief.data(), {g.ntheta(), g.ny(), g.nx()}, g.row_stride());
  if (!s.ok()) return s;

  Json j;
  j["format"] = kFormat;
  j["version"] = 1;
  j["array"] = std::filesystem::path(npy_path).filename().string();
  j["dtype"] = "float32";
  j["shape"] = {g.ntheta(), g.ny(), g.nx()};
  j["layout"] = "[theta][y][x], C order, x fastest";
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
  j["total_mass"] = TotalMass(belief);
  j["extra"] = metadata.extra;
  return WriteTextFileAtomically(sidecar, j.dump(2) + "\n");
}

Result<LoadedBelief> LoadBelief(const std::string& npy_path) {
  const std::string sidecar = BeliefSidecarPath(npy_path);
  std::ifstream in(sidecar);
  if (!in) return MakeError(sidecar, 0, "", "cannot open the belief's JSON sidecar");
  std::stringstream text;
  text << in.rdbuf();
  Json j = Json::parse(text.str(), nullptr, /*allow_exceptions=*/false);
  if (j.is_discarded()) return MakeError(sidecar, 0, "", "not valid JSON");
  if (!j.is_object()) return MakeError(sidecar, 0, "", "must hold a JSON object");
  if (j.contains("format") && j["format"] != kFormat) {
    return MakeError(sidecar, 0, "format", std::string("expected \"") + kFormat + "\"");
  }

  Result<GeometryFields> fields = ReadGeometryFields(j, sidecar);
  if (!fields.ok()) return fields.error();
  const GeometryFields& f = fields.value();
  Result<GridGeometry> geometry =
      GridGeometry::Create(f.origin_x, f.origin_y, f.xy_res, f.nx, f.ny, f.ntheta);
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

  LoadedBelief out;
  if (j.contains("map_to_world")) {
    const Json& m = j["map_to_world"];
    for (const char* key : {"x", "y", "yaw"}) {
      if (!m.is_object() || !m.contains(key) || !m[key].is_number()) {
        return MakeError(sidecar, 0, std::string("map_to_world.") + key, "must be a number");
      }
    }
    out.metadata.map_to_world = {m["x"].get<double>(), m["y"].get<double>(),
                                 m["yaw"].get<double>()};
  }
  if (j.contains("map_file")) {
    if (!j["map_file"].is_string()) return MakeError(sidecar, 0, "map_file", "must be a string");
    out.metadata.map_file = j["map_file"].get<std::string>();
  }
  if (j.contains("extra")) {
    if (!j["extra"].is_object()) return MakeError(sidecar, 0, "extra", "must be a JSON object");
    out.metadata.extra = j["extra"];
  }

  Result<NpyArray<float>> array = ReadNpyFloat32(npy_path);
  if (!array.ok()) return array.error();
  const std::vector<std::int64_t> want = {g.ntheta(), g.ny(), g.nx()};
  if (array.value().shape != want) {
    return MakeError(npy_path, 0, "shape",
                     "array has shape " + NpyShapeString(array.value().shape) + " but " + sidecar +
                         " describes " + NpyShapeString(want));
  }
  const std::vector<float>& values = array.value().data;
  out.belief = Belief(g);
  std::size_t k = 0;
  for (int it = 0; it < g.ntheta(); ++it) {
    for (int iy = 0; iy < g.ny(); ++iy) {
      float* row = out.belief.Row(it, iy);
      for (int ix = 0; ix < g.nx(); ++ix, ++k) {
        const float v = values[k];
        if (!std::isfinite(v) || v < 0) {
          std::ostringstream msg;
          msg << "cell (theta " << it << ", y " << iy << ", x " << ix << ") is " << v
              << "; belief values must be finite and non-negative";
          return MakeError(npy_path, 0, "data", msg.str());
        }
        row[ix] = v;
      }
    }
  }
  return out;
}

}  // namespace amloc
