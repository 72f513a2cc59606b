#include "engine/io/sparse_belief_io.h"

#include <cmath>
#include <set>
#include <sstream>
#include <utility>

#include "engine/io/atomic_file.h"
#include "engine/io/belief_sidecar.h"
#include "engine/io/npy.h"

namespace amloc {
namespace {

constexpr char kFormat[] = "amloc-sparse-belief";

using Json = nlohmann::json;

// Returns the shape of the tiles' array.
std::vector<std::int64_t> TilesShape(const SparseBeliefData& b) {
  return {static_cast<std::int64_t>(b.tiles.size()), b.geometry.ntheta(), b.tile_size, b.tile_size};
}

// Reads a required non-negative finite number of the sidecar.
Result<double> NonNegativeField(const Json& j, const std::string& key, const std::string& file) {
  if (!j.contains(key) || !j[key].is_number()) return MakeError(file, 0, key, "must be a number");
  const double v = j[key].get<double>();
  if (!std::isfinite(v) || v < 0) return MakeError(file, 0, key, "must be finite and >= 0");
  return v;
}

// Reads "tiles": distinct [ix0, iy0] pairs on the tile lattice inside the grid.
Result<std::vector<SparseBeliefData::TileOrigin>> ReadTiles(const Json& j, const GridGeometry& g,
                                                            int size, const std::string& file) {
  if (!j.contains("tiles") || !j["tiles"].is_array())
    return MakeError(file, 0, "tiles", "must be an array of [ix0, iy0] pairs");
  std::vector<SparseBeliefData::TileOrigin> tiles;
  std::set<std::pair<int, int>> seen;
  for (std::size_t t = 0; t < j["tiles"].size(); ++t) {
    const Json& pair = j["tiles"][t];
    const std::string field = "tiles[" + std::to_string(t) + "]";
    if (!pair.is_array() || pair.size() != 2 || !pair[0].is_number_integer() ||
        !pair[1].is_number_integer())
      return MakeError(file, 0, field, "must be a pair of integers [ix0, iy0]");
    const long long ix = pair[0].get<long long>(), iy = pair[1].get<long long>();
    if (ix < 0 || iy < 0 || ix >= g.nx() || iy >= g.ny() || ix % size != 0 || iy % size != 0)
      return MakeError(file, 0, field,
                       "must be a multiple of tile_size inside the " + std::to_string(g.nx()) +
                           " x " + std::to_string(g.ny()) + " grid");
    if (!seen.insert({static_cast<int>(ix), static_cast<int>(iy)}).second)
      return MakeError(file, 0, field, "repeats an earlier tile");
    tiles.push_back({static_cast<int>(ix), static_cast<int>(iy)});
  }
  return tiles;
}

}  // namespace

Result<bool> IsSparseBeliefFile(const std::string& npy_path) {
  const std::string sidecar = BeliefSidecarPath(npy_path);
  Result<Json> j = ReadSidecar(sidecar, kFormat);
  if (j.ok()) return j.value().contains("format");
  if (j.error().field == "format") return false;
  return j.error();
}

Status SaveSparseBelief(const std::string& npy_path, const SparseBeliefData& belief,
                        const BeliefMetadata& metadata) {
  const std::string sidecar = BeliefSidecarPath(npy_path);
  if (!metadata.extra.is_object())
    return MakeError(sidecar, 0, "extra", "free-form metadata must be a JSON object");
  Status s = WriteNpy(npy_path, belief.values.data(), TilesShape(belief));
  if (!s.ok()) return s;
  Json j = SidecarJson(kFormat, npy_path, belief.geometry, metadata);
  j["shape"] = TilesShape(belief);
  j["layout"] = "[tile][theta][y][x], C order, x fastest";
  j["tile_size"] = belief.tile_size;
  Json tiles = Json::array();
  for (const SparseBeliefData::TileOrigin& t : belief.tiles) tiles.push_back({t.ix, t.iy});
  j["tiles"] = tiles;
  j["remainder"] = belief.remainder;
  j["remainder_cells"] = belief.remainder_cells;
  double total = belief.remainder;
  for (float v : belief.values) total += v;
  j["total_mass"] = total;
  return WriteTextFileAtomically(sidecar, j.dump(2) + "\n");
}

Result<LoadedSparseBelief> LoadSparseBelief(const std::string& npy_path) {
  const std::string sidecar = BeliefSidecarPath(npy_path);
  Result<Json> read = ReadSidecar(sidecar, kFormat);
  if (!read.ok()) return read.error();
  const Json& j = read.value();
  if (!j.contains("format")) return MakeError(sidecar, 0, "format", "missing");
  LoadedSparseBelief out;
  SparseBeliefData& b = out.belief;
  Result<GridGeometry> geometry = ReadSidecarGeometry(j, sidecar, kMaxSparseCells);
  if (!geometry.ok()) return geometry.error();
  b.geometry = geometry.value();
  if (!j.contains("tile_size") || !j["tile_size"].is_number_integer() ||
      j["tile_size"].get<long long>() <= 0 || j["tile_size"].get<long long>() > 4096)
    return MakeError(sidecar, 0, "tile_size", "must be an integer in [1, 4096]");
  b.tile_size = static_cast<int>(j["tile_size"].get<long long>());
  Result<std::vector<SparseBeliefData::TileOrigin>> tiles =
      ReadTiles(j, b.geometry, b.tile_size, sidecar);
  if (!tiles.ok()) return tiles.error();
  b.tiles = std::move(tiles).value();
  for (auto [key, value] :
       {std::pair{"remainder", &b.remainder}, std::pair{"remainder_cells", &b.remainder_cells}}) {
    Result<double> number = NonNegativeField(j, key, sidecar);
    if (!number.ok()) return number.error();
    *value = number.value();
  }
  Result<BeliefMetadata> metadata = ReadSidecarMetadata(j, sidecar);
  if (!metadata.ok()) return metadata.error();
  out.metadata = std::move(metadata).value();

  Result<NpyArray<float>> array = ReadNpyFloat32(npy_path);
  if (!array.ok()) return array.error();
  if (array.value().shape != TilesShape(b)) {
    return MakeError(npy_path, 0, "shape",
                     "array has shape " + NpyShapeString(array.value().shape) + " but " + sidecar +
                         " describes " + NpyShapeString(TilesShape(b)));
  }
  b.values = std::move(array.value().data);
  for (std::size_t k = 0; k < b.values.size(); ++k) {
    if (!std::isfinite(b.values[k]) || b.values[k] < 0) {
      std::ostringstream msg;
      msg << "value " << k << " is " << b.values[k]
          << "; belief values must be finite and non-negative";
      return MakeError(npy_path, 0, "data", msg.str());
    }
  }
  return out;
}

}  // namespace amloc
