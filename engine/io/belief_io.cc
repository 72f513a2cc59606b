#include "engine/io/belief_io.h"

#include <cmath>
#include <filesystem>
#include <sstream>
#include <utility>
#include <vector>

#include "engine/io/atomic_file.h"
#include "engine/io/belief_sidecar.h"
#include "engine/io/npy.h"
#include "engine/io/npz.h"

namespace amloc {

namespace {

constexpr char kFormat[] = "amloc-belief";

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

  nlohmann::json j = SidecarJson(kFormat, npy_path, g, metadata);
  j["shape"] = {g.ntheta(), g.ny(), g.nx()};
  j["layout"] = "[theta][y][x], C order, x fastest";
  j["total_mass"] = TotalMass(belief);
  return WriteTextFileAtomically(sidecar, j.dump(2) + "\n");
}

Status SaveBeliefNpz(const std::string& npz_path, const Belief& belief,
                     const BeliefMetadata& metadata) {
  const GridGeometry& g = belief.geometry();
  if (!metadata.extra.is_object()) {
    return MakeError(npz_path, 0, "extra", "free-form metadata must be a JSON object");
  }
  if (g.cells() == 0) return MakeError(npz_path, 0, "", "empty belief");
  // Grid-frame cell centres, moved into the world where the grid is not rotated in it.
  const Pose2& to_world = metadata.map_to_world;
  const bool world = to_world.theta == 0;
  std::vector<double> theta(g.ntheta()), y(g.ny()), x(g.nx());
  for (int i = 0; i < g.ntheta(); ++i) theta[i] = g.BinTheta(i);
  for (int i = 0; i < g.ny(); ++i) y[i] = g.CellCenterY(i) + (world ? to_world.y : 0);
  for (int i = 0; i < g.nx(); ++i) x[i] = g.CellCenterX(i) + (world ? to_world.x : 0);
  nlohmann::json j = SidecarJson(kFormat, "belief.npy", g, metadata);
  j["shape"] = {g.ntheta(), g.ny(), g.nx()};
  j["layout"] = "[theta][y][x], C order, x fastest";
  j["total_mass"] = TotalMass(belief);
  j["axes_frame"] = world ? "world" : "grid";
  const auto axis = [](const std::vector<double>& v) {
    return NpyBytes(NpyDtype::kFloat64, {static_cast<std::int64_t>(v.size())}, v.data(), v.size());
  };
  return WriteNpz(npz_path,
                  {{"belief.npy", NpyBytes(NpyDtype::kFloat32, {g.ntheta(), g.ny(), g.nx()},
                                           belief.data(), g.row_stride())},
                   {"theta_rad.npy", axis(theta)},
                   {"y_m.npy", axis(y)},
                   {"x_m.npy", axis(x)},
                   {"metadata.json", j.dump(2) + "\n"}});
}

Result<LoadedBelief> LoadBelief(const std::string& npy_path) {
  const std::string sidecar = BeliefSidecarPath(npy_path);
  Result<nlohmann::json> j = ReadSidecar(sidecar, kFormat);
  if (!j.ok()) return j.error();
  Result<GridGeometry> geometry = ReadSidecarGeometry(j.value(), sidecar, kMaxDenseCells);
  if (!geometry.ok()) return geometry.error();
  const GridGeometry& g = geometry.value();
  Result<BeliefMetadata> metadata = ReadSidecarMetadata(j.value(), sidecar);
  if (!metadata.ok()) return metadata.error();
  LoadedBelief out;
  out.metadata = std::move(metadata).value();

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
