// Beliefs on disk (docs/model.md §3): `b.npy` holds the float32 array of shape
// (nθ, ny, nx) in C order, without the in-memory row padding, so numpy.load
// opens it as is; `b.json` (same stem) holds the geometry:
//
//   {"format": "amloc-belief", "version": 2, "array": "b.npy", "dtype": "float32",
//    "shape": [nθ, ny, nx], "origin_x_m": …, "origin_y_m": …, "xy_res_m": …,
//    "nx": …, "ny": …, "ntheta": …, "theta_res_rad": 2π/nθ,
//    "frame": "grid (map frame) …", "angle_convention": "bin k centred at k·2π/ntheta …",
//    "map_to_world": {"x_m": …, "y_m": …, "yaw_rad": …}, "map_file": "…",
//    "total_mass": Σ Bel, "extra": {free-form fields}}
//
// Cell (ix, iy) covers [origin_x_m + ix·xy_res_m, origin_x_m + (ix+1)·xy_res_m) ×
// (the same in y) in the grid (map) frame; map_to_world places that frame in the
// world. Version 1 wrote the same keys without their unit suffixes; both are read.
#ifndef AMLOC_ENGINE_IO_BELIEF_IO_H_
#define AMLOC_ENGINE_IO_BELIEF_IO_H_

#include <nlohmann/json.hpp>
#include <string>

#include "engine/common/pose.h"
#include "engine/common/status.h"
#include "engine/grid/belief.h"

namespace amloc {

// What a belief file records beside the grid geometry.
struct BeliefMetadata {
  Pose2 map_to_world;    // the grid (map) frame in the world: the map's origin
  std::string map_file;  // map the grid was built from (may be empty)
  nlohmann::json extra = nlohmann::json::object();  // free-form fields (step, time, …)
};

// A belief read back from disk with its metadata.
struct LoadedBelief {
  Belief belief;
  BeliefMetadata metadata;
};

// Returns the sidecar path of a belief array: `path` with its extension replaced
// by ".json" ("run/b.npy" → "run/b.json").
std::string BeliefSidecarPath(const std::string& npy_path);

// Writes `belief` to `npy_path` and its geometry and `metadata` to the sidecar,
// each atomically. Errors name the file that could not be written; `extra` must
// be a JSON object.
Status SaveBelief(const std::string& npy_path, const Belief& belief,
                  const BeliefMetadata& metadata);

// Writes `belief` as a compressed NumPy archive `npz_path` (numpy.load opens it):
// "belief" (float32 (nθ, ny, nx)), its axes at cell centres "theta_rad", "y_m" and
// "x_m" (float64; in the world frame when the grid is not rotated in it, else in
// the grid frame, as "axes_frame" says) and "metadata.json", the sidecar's fields
// with `metadata`. Replaced atomically; errors name the file.
Status SaveBeliefNpz(const std::string& npz_path, const Belief& belief,
                     const BeliefMetadata& metadata);

// Returns the belief in `npy_path` and its sidecar. Errors name the file and the
// field at fault: a missing or ill-typed sidecar field, a geometry the grid
// refuses, an array whose shape differs from the sidecar's (field "shape"), or a
// value that is NaN, infinite or negative (field "data").
Result<LoadedBelief> LoadBelief(const std::string& npy_path);

}  // namespace amloc

#endif  // AMLOC_ENGINE_IO_BELIEF_IO_H_
