// Checkpoints of a localization run (`--checkpoint`, `--resume`): the dense
// belief and where the run stood, so that a run killed mid-log (SIGKILL, power
// loss) continues from its last checkpoint and ends with the same poses and
// summary as an uninterrupted run.
//
// `ckpt.json` holds the state and names the belief's array, `ckpt.<step>.npy`
// (float32 (nθ, ny, nx), as a dense belief file). Each checkpoint writes its new
// array first and then replaces the JSON atomically, which commits it; the
// previous array is removed after. So the JSON on disk always names an array
// that is whole.
#ifndef AMLOC_ENGINE_APP_LOCALIZE_CHECKPOINT_H_
#define AMLOC_ENGINE_APP_LOCALIZE_CHECKPOINT_H_

#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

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

// A checkpoint read back: the state and the dense belief.
struct LocalizeCheckpoint {
  CheckpointState state;
  Belief belief;
};

// Writes `state` and `belief` as described above; errors name the file.
Status WriteCheckpoint(const std::string& path, const CheckpointState& state, const Belief& belief);

// Returns the checkpoint in `path`; errors name the file and the field.
Result<LocalizeCheckpoint> ReadCheckpoint(const std::string& path);

// Returns an error naming the first key of `saved` (a fingerprint) whose value
// `now` does not share, with both values; ok when they agree.
Status CheckSameFingerprint(const nlohmann::json& saved, const nlohmann::json& now,
                            const std::string& path);

}  // namespace amloc

#endif  // AMLOC_ENGINE_APP_LOCALIZE_CHECKPOINT_H_
