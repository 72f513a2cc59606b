// Checkpoints of a localization run (`--checkpoint`, `--resume`): the belief
// and where the run stood, so that a run killed mid-log (SIGKILL, power loss)
// continues from its last checkpoint and ends with the same poses and summary as
// an uninterrupted run.
//
// `ckpt.json` holds the state and names the belief's array, `ckpt.<step>.npy`:
// the dense belief, float32 (nθ, ny, nx) as a dense belief file; for an adaptive
// run its coarse level the same way, or, once on the tiles, the tiles (T, nθ,
// 16, 16) as a sparse belief file holds them with their slice masses in
// `ckpt.<step>.masses.npy` (float64 (T, nθ)), so that it restores bit for bit.
// Each checkpoint writes its new arrays first and then replaces the JSON
// atomically, which commits it; the previous arrays are removed after. So the
// JSON on disk always names arrays that are whole.
#ifndef AMLOC_ENGINE_APP_LOCALIZE_CHECKPOINT_H_
#define AMLOC_ENGINE_APP_LOCALIZE_CHECKPOINT_H_

#include <cstdint>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "engine/adaptive/adaptive_filter.h"
#include "engine/common/status.h"
#include "engine/eval/localization_metrics.h"
#include "engine/filter/belief_filter.h"
#include "engine/grid/belief.h"

namespace amloc {

// Where the run stood after update `step`.
struct CheckpointState {
  int step = 0;  // updates done
  // What must be the same to resume: map, log, grid, model and options (JSON).
  nlohmann::json fingerprint = nlohmann::json::object();
  ReadingCounts readings;
  std::vector<StepError> errors;  // per update
  std::vector<double> mode_masses;
  int timestamps_backwards = 0;
  int resets = 0;
  double filter_seconds = 0;
  std::string selector_state;     // the beam selector's random engine
  std::uint64_t poses_bytes = 0;  // the poses CSV's length after update `step`
};

// A checkpoint read back: the state and the dense belief, or an adaptive run's state.
struct LocalizeCheckpoint {
  CheckpointState state;
  Belief belief;                               // a dense run's
  std::optional<AdaptiveCheckpoint> adaptive;  // an adaptive run's
};

// Writes `state` and the dense `belief` as described above; errors name the file.
Status WriteCheckpoint(const std::string& path, const CheckpointState& state, const Belief& belief);
// Writes `state` and an adaptive run's `adaptive` state; errors name the file.
Status WriteCheckpoint(const std::string& path, const CheckpointState& state,
                       const AdaptiveCheckpoint& adaptive);

// Returns the checkpoint in `path`; errors name the file and the field.
Result<LocalizeCheckpoint> ReadCheckpoint(const std::string& path);

// Returns an error naming the first key of `saved` (a fingerprint) whose value
// `now` does not share, with both values; ok when they agree.
Status CheckSameFingerprint(const nlohmann::json& saved, const nlohmann::json& now,
                            const std::string& path);

}  // namespace amloc

#endif  // AMLOC_ENGINE_APP_LOCALIZE_CHECKPOINT_H_
