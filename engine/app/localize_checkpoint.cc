#include "engine/app/localize_checkpoint.h"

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

// Returns the array of `path`'s checkpoint after update `step`: ckpt.json → ckpt.000020.npy.
std::filesystem::path ArrayPath(const std::string& path, int step) {
  char suffix[32];
  std::snprintf(suffix, sizeof(suffix), ".%06d.npy", step);
  std::filesystem::path array = path;
  array.replace_extension();
  array += suffix;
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

}  // namespace

Status WriteCheckpoint(const std::string& path, const CheckpointState& c, const Belief& belief) {
  const GridGeometry& g = belief.geometry();
  const std::filesystem::path array = ArrayPath(path, c.step);
  Status s =
      WriteNpyRows(array.string(), belief.data(), {g.ntheta(), g.ny(), g.nx()}, g.row_stride());
  if (!s.ok()) return s;
  Json j = SidecarJson(kFormat, array.string(), g, BeliefMetadata());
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
  // Read the previous array's name before the new JSON replaces it.
  std::filesystem::path previous;
  if (Result<Json> old = ReadSidecar(path, kFormat);
      old.ok() && old.value().contains("array") && old.value()["array"].is_string()) {
    previous = std::filesystem::path(path).parent_path() / old.value()["array"].get<std::string>();
  }
  s = WriteTextFileAtomically(path, j.dump(1) + "\n");
  if (!s.ok()) return s;
  std::error_code ignored;
  if (!previous.empty() && previous != array) std::filesystem::remove(previous, ignored);
  return Status();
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
  Result<GridGeometry> geometry = ReadSidecarGeometry(j, path, kMaxDenseCells);
  if (!geometry.ok()) return geometry.error();
  const GridGeometry& g = geometry.value();
  const std::string array_path = (std::filesystem::path(path).parent_path() / array).string();
  Result<NpyArray<float>> values = ReadNpyFloat32(array_path);
  if (!values.ok()) return values.error();
  if (values.value().shape != std::vector<std::int64_t>{g.ntheta(), g.ny(), g.nx()})
    return MakeError(array_path, 0, "shape", "does not match " + path);
  checkpoint.belief = Belief(g);
  std::size_t k = 0;
  for (int it = 0; it < g.ntheta(); ++it) {
    for (int iy = 0; iy < g.ny(); ++iy) {
      float* row = checkpoint.belief.Row(it, iy);
      for (int ix = 0; ix < g.nx(); ++ix) {
        const float v = values.value().data[k++];
        if (!std::isfinite(v) || v < 0) return MakeError(array_path, 0, "data", "not a belief");
        row[ix] = v;
      }
    }
  }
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
