#include "engine/app/localize_checkpoint.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <utility>

#include "engine/io/atomic_file.h"
#include "engine/io/belief_sidecar.h"
#include "engine/io/npy.h"

namespace amloc {
namespace {

constexpr char kFormat[] = "amloc-checkpoint";

using Json = nlohmann::json;

// Returns the array of `path`'s checkpoint after update `step`: ckpt.json →
// ckpt.000020.npy (or, with `kind` "masses", ckpt.000020.masses.npy).
std::filesystem::path ArrayPath(const std::string& path, int step, const std::string& kind = "") {
  char suffix[32];
  std::snprintf(suffix, sizeof(suffix), ".%06d", step);
  std::filesystem::path array = path;
  array.replace_extension();
  array += suffix;
  if (!kind.empty()) array += "." + kind;
  array += ".npy";
  return array;
}

Json OptionalNumber(const std::optional<double>& value) {
  return value ? Json(*value) : Json(nullptr);
}

// Reads field `key` of `j` into `value`, an error naming it when it is not of type T.
template <typename T>
Status Read(const Json& j, const std::string& key, const std::string& file, T& value) {
  if (!j.contains(key)) return MakeError(file, 0, key, "missing");
  try {
    value = j[key].get<T>();
  } catch (const Json::exception&) {
    return MakeError(file, 0, key, "has the wrong type");
  }
  return Status();
}

// Adds the run's state `c` to the checkpoint's JSON `j`.
void AddState(const CheckpointState& c, Json& j) {
  j["step"] = c.step;
  j["fingerprint"] = c.fingerprint;
  j["readings"] = {c.readings.used, c.readings.not_finite, c.readings.non_positive,
                   c.readings.beyond_max};
  Json errors = Json::array();
  for (const StepError& e : c.errors)
    errors.push_back({OptionalNumber(e.xy_m), OptionalNumber(e.theta_deg)});
  j["errors"] = errors;
  j["mode_masses"] = c.mode_masses;
  j["timestamps_backwards"] = c.timestamps_backwards;
  j["resets"] = c.resets;
  j["filter_seconds"] = c.filter_seconds;
  j["selector_state"] = c.selector_state;
  j["poses_bytes"] = c.poses_bytes;
}

// Returns the files a checkpoint's JSON names beside it: its array, and an
// adaptive run's slice masses.
std::vector<std::filesystem::path> NamedArrays(const Json& j, const std::string& path) {
  const std::filesystem::path dir = std::filesystem::path(path).parent_path();
  std::vector<std::filesystem::path> files;
  if (j.contains("array") && j["array"].is_string())
    files.push_back(dir / j["array"].get<std::string>());
  if (j.contains("adaptive") && j["adaptive"].is_object() &&
      j["adaptive"].contains("slice_masses") && j["adaptive"]["slice_masses"].is_string())
    files.push_back(dir / j["adaptive"]["slice_masses"].get<std::string>());
  return files;
}

// Replaces the checkpoint at `path` by `j`, whose arrays are written, then
// removes the arrays of the checkpoint it replaced.
Status Commit(const std::string& path, const Json& j) {
  std::vector<std::filesystem::path> previous;
  if (Result<Json> old = ReadSidecar(path, kFormat); old.ok())
    previous = NamedArrays(old.value(), path);
  Status s = WriteTextFileAtomically(path, j.dump(1) + "\n");
  if (!s.ok()) return s;
  const std::vector<std::filesystem::path> now = NamedArrays(j, path);
  std::error_code ignored;
  for (const std::filesystem::path& file : previous) {
    if (std::find(now.begin(), now.end(), file) == now.end())
      std::filesystem::remove(file, ignored);
  }
  return Status();
}

// Writes `belief` as the checkpoint's array; returns its sidecar fields.
Result<Json> WriteDenseArray(const std::string& path, int step, const Belief& belief) {
  const GridGeometry& g = belief.geometry();
  const std::filesystem::path array = ArrayPath(path, step);
  Status s =
      WriteNpyRows(array.string(), belief.data(), {g.ntheta(), g.ny(), g.nx()}, g.row_stride());
  if (!s.ok()) return s.error();
  return SidecarJson(kFormat, array.string(), g, BeliefMetadata());
}

// Reads the dense array the checkpoint `j` (from `path`) names, of its grid.
Result<Belief> ReadDenseArray(const Json& j, const std::string& path,
                              const std::string& array_path) {
  Result<GridGeometry> geometry = ReadSidecarGeometry(j, path, kMaxDenseCells);
  if (!geometry.ok()) return geometry.error();
  const GridGeometry& g = geometry.value();
  Result<NpyArray<float>> values = ReadNpyFloat32(array_path);
  if (!values.ok()) return values.error();
  if (values.value().shape != std::vector<std::int64_t>{g.ntheta(), g.ny(), g.nx()})
    return MakeError(array_path, 0, "shape", "does not match " + path);
  Belief belief(g);
  std::size_t k = 0;
  for (int it = 0; it < g.ntheta(); ++it) {
    for (int iy = 0; iy < g.ny(); ++iy) {
      float* row = belief.Row(it, iy);
      for (int ix = 0; ix < g.nx(); ++ix) {
        const float v = values.value().data[k++];
        if (!std::isfinite(v) || v < 0) return MakeError(array_path, 0, "data", "not a belief");
        row[ix] = v;
      }
    }
  }
  return belief;
}

// Reads the tiles, remainder and slice masses of a tiled adaptive checkpoint.
Status ReadTiles(const Json& j, const std::string& path, const std::string& array_path,
                 AdaptiveCheckpoint& c) {
  const Json& a = j["adaptive"];
  std::vector<std::vector<int>> tiles;
  std::string masses_name;
  for (Status s : {Read(a, "tiles", path, tiles), Read(a, "remainder", path, c.sparse.remainder),
                   Read(a, "remainder_cells", path, c.sparse.remainder_cells),
                   Read(a, "slice_masses", path, masses_name)}) {
    if (!s.ok()) return s;
  }
  Result<GridGeometry> geometry = ReadSidecarGeometry(j, path, kMaxSparseCells);
  if (!geometry.ok()) return geometry.error();
  c.sparse.geometry = geometry.value();
  const std::int64_t n = c.sparse.geometry.ntheta(),
                     count = static_cast<std::int64_t>(tiles.size());
  for (const std::vector<int>& t : tiles) {
    if (t.size() != 2) return MakeError(path, 0, "tiles", "entries are [ix0, iy0]");
    c.sparse.tiles.push_back({t[0], t[1]});
  }
  Result<NpyArray<float>> values = ReadNpyFloat32(array_path);
  if (!values.ok()) return values.error();
  if (values.value().shape != std::vector<std::int64_t>{count, n, 16, 16})
    return MakeError(array_path, 0, "shape", "does not match the tiles of " + path);
  for (float v : values.value().data) {
    if (!std::isfinite(v) || v < 0) return MakeError(array_path, 0, "data", "not a belief");
  }
  c.sparse.values = std::move(values.value().data);
  const std::string masses_path =
      (std::filesystem::path(path).parent_path() / masses_name).string();
  Result<NpyArray<double>> masses = ReadNpyFloat64(masses_path);
  if (!masses.ok()) return masses.error();
  if (masses.value().shape != std::vector<std::int64_t>{count, n})
    return MakeError(masses_path, 0, "shape", "does not match the tiles of " + path);
  c.slice_masses = std::move(masses.value().data);
  return Status();
}

}  // namespace

Status WriteCheckpoint(const std::string& path, const CheckpointState& c, const Belief& belief) {
  Result<Json> j = WriteDenseArray(path, c.step, belief);
  if (!j.ok()) return j.error();
  AddState(c, j.value());
  return Commit(path, j.value());
}

Status WriteCheckpoint(const std::string& path, const CheckpointState& c,
                       const AdaptiveCheckpoint& adaptive) {
  Json level = {{"tiled", adaptive.tiled},
                {"handoffs", adaptive.handoffs},
                {"respreads", adaptive.respreads},
                {"peak_tiles", adaptive.peak_tiles},
                {"last_epsilon", adaptive.last_epsilon}};
  Json j;
  if (!adaptive.tiled) {
    Result<Json> dense = WriteDenseArray(path, c.step, adaptive.coarse);
    if (!dense.ok()) return dense.error();
    j = std::move(dense).value();
  } else {
    const SparseBeliefData& sparse = adaptive.sparse;
    const std::int64_t count = static_cast<std::int64_t>(sparse.tiles.size());
    const std::int64_t n = sparse.geometry.ntheta();
    const std::filesystem::path array = ArrayPath(path, c.step);
    const std::filesystem::path masses = ArrayPath(path, c.step, "masses");
    Status s = WriteNpy(array.string(), sparse.values.data(),
                        {count, n, sparse.tile_size, sparse.tile_size});
    if (!s.ok()) return s;
    s = WriteNpy(masses.string(), adaptive.slice_masses.data(), {count, n});
    if (!s.ok()) return s;
    j = SidecarJson(kFormat, array.string(), sparse.geometry, BeliefMetadata());
    Json tiles = Json::array();
    for (const SparseBeliefData::TileOrigin& t : sparse.tiles) tiles.push_back({t.ix, t.iy});
    level["tiles"] = tiles;
    level["remainder"] = sparse.remainder;
    level["remainder_cells"] = sparse.remainder_cells;
    level["slice_masses"] = masses.filename().string();
  }
  j["adaptive"] = level;
  AddState(c, j);
  return Commit(path, j);
}

Result<LocalizeCheckpoint> ReadCheckpoint(const std::string& path) {
  Result<Json> read = ReadSidecar(path, kFormat);
  if (!read.ok()) return read.error();
  const Json& j = read.value();
  if (!j.contains("format")) return MakeError(path, 0, "format", "missing");
  LocalizeCheckpoint checkpoint;
  CheckpointState& c = checkpoint.state;
  std::vector<int> readings;
  std::vector<std::vector<Json>> errors;
  std::string array;
  for (Status s :
       {Read(j, "step", path, c.step), Read(j, "fingerprint", path, c.fingerprint),
        Read(j, "readings", path, readings), Read(j, "errors", path, errors),
        Read(j, "mode_masses", path, c.mode_masses),
        Read(j, "timestamps_backwards", path, c.timestamps_backwards),
        Read(j, "resets", path, c.resets), Read(j, "filter_seconds", path, c.filter_seconds),
        Read(j, "selector_state", path, c.selector_state),
        Read(j, "poses_bytes", path, c.poses_bytes), Read(j, "array", path, array)}) {
    if (!s.ok()) return s.error();
  }
  if (readings.size() != 4) return MakeError(path, 0, "readings", "must hold 4 counts");
  c.readings = {readings[0], readings[1], readings[2], readings[3]};
  if (c.step < 1 || errors.size() != static_cast<std::size_t>(c.step) ||
      c.mode_masses.size() != errors.size())
    return MakeError(path, 0, "errors", "must hold one entry per update");
  for (const std::vector<Json>& e : errors) {
    StepError step;
    if (e.size() != 2) return MakeError(path, 0, "errors", "entries are [xy_m, theta_deg]");
    if (e[0].is_number()) step.xy_m = e[0].get<double>();
    if (e[1].is_number()) step.theta_deg = e[1].get<double>();
    c.errors.push_back(step);
  }
  const std::string array_path = (std::filesystem::path(path).parent_path() / array).string();
  if (!j.contains("adaptive")) {
    Result<Belief> belief = ReadDenseArray(j, path, array_path);
    if (!belief.ok()) return belief.error();
    checkpoint.belief = std::move(belief).value();
    return checkpoint;
  }
  const Json& a = j["adaptive"];
  if (!a.is_object()) return MakeError(path, 0, "adaptive", "must be a JSON object");
  AdaptiveCheckpoint adaptive;
  for (Status s :
       {Read(a, "tiled", path, adaptive.tiled), Read(a, "handoffs", path, adaptive.handoffs),
        Read(a, "respreads", path, adaptive.respreads),
        Read(a, "peak_tiles", path, adaptive.peak_tiles),
        Read(a, "last_epsilon", path, adaptive.last_epsilon)}) {
    if (!s.ok()) return s.error();
  }
  if (adaptive.tiled) {
    Status tiles = ReadTiles(j, path, array_path, adaptive);
    if (!tiles.ok()) return tiles.error();
  } else {
    Result<Belief> coarse = ReadDenseArray(j, path, array_path);
    if (!coarse.ok()) return coarse.error();
    adaptive.coarse = std::move(coarse).value();
  }
  checkpoint.adaptive = std::move(adaptive);
  return checkpoint;
}

Status CheckSameFingerprint(const Json& saved, const Json& now, const std::string& path) {
  for (const auto& [key, value] : now.items()) {
    const Json was = saved.contains(key) ? saved[key] : Json(nullptr);
    if (was != value) {
      return MakeError(path, 0, key,
                       "this run has " + value.dump() + ", the checkpoint was taken with " +
                           was.dump() + "; resume with the options of the run it came from");
    }
  }
  return Status();
}

}  // namespace amloc
