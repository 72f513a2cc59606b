// Passive global localization over a recorded log or a live robot (`amloc
// localize`): build the world from the log's first scan, run the filter over
// every scan from a uniform prior, and write poses, summary, belief and pictures.
#ifndef AMLOC_ENGINE_APP_LOCALIZE_RUN_H_
#define AMLOC_ENGINE_APP_LOCALIZE_RUN_H_

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "engine/app/localize_summary.h"
#include "engine/app/log_input.h"
#include "engine/common/status.h"
#include "engine/entropy/beam_selector.h"
#include "engine/eval/localization_metrics.h"
#include "engine/io/belief_picture.h"
#include "engine/log/log_reader.h"
#include "engine/world/world.h"

namespace amloc {

// What a run writes; empty = not written.
struct LocalizeOutputs {
  std::string poses_csv;                            // a row per update, streamed
  std::string summary_json;                         // LocalizeSummary::ToJson
  std::string belief_out;                           // the final belief (.npy and JSON sidecar)
  std::string png_dir;                              // belief pictures
  FigureFormat figure_format = FigureFormat::kPng;  // of the pictures and the strip
  int png_every = 25;  // pictures at updates 1–5, every png_every-th, and the last
  ThetaReduction picture_theta = ThetaReduction::kMax;  // how pictures collapse θ
  // Updates side by side in png_dir/strip.<format>, in this order (0 = the last), as the
  // paper's Fig. 14; each is also pictured on its own.
  std::vector<int> strip;
  // Checkpoints of the run (localize_checkpoint.h), every checkpoint_every updates.
  std::string checkpoint;
  int checkpoint_every = 50;
};

struct LocalizeOptions {
  WorldOptions world;
  LogInput input;
  LocalizeOutputs outputs;
  Tolerance tolerance;  // what counts as localized, against the log's truth
  // Kidnapped robot: before each sensor update after the first, mix this share of
  // a uniform belief over the free cells into Bel (0 = off).
  double recovery = 0;
  std::string prior_belief;  // .npy to start from instead of uniform
  std::string resume;        // a checkpoint of this run to continue from
  // Active sensing: one beam per scan, chosen by expected entropy or at random
  // (a faithful replay: the robot could have read any beam of the scan).
  SensingPolicy sensing = SensingPolicy::kAllBeams;
  EntropyMethod sensing_method = EntropyMethod::kExact;
  std::uint64_t seed = 1;
};

// What the caller hears while the run goes on (printing is the caller's).
struct LocalizeProgress {
  enum class Stage { kModel, kStep, kWarning } stage = Stage::kStep;
  int step = 0;
  double time = 0;
  double entropy = 0;
  std::optional<double> error_xy_m;
  std::string message;
};

using ProgressCallback = std::function<void(const LocalizeProgress&)>;

// Runs the localization and returns its summary (also written to
// outputs.summary_json). Errors: unreadable map or log, a grid refused for memory
// (code kRefusedMemory), a log without scans of the chosen sensor, a malformed
// line under `strict`, an output that cannot be written. A run cut short
// (SIGINT/SIGTERM, a lost or stalled live robot, or any of those errors after the
// first update) writes its outputs with "complete": false and "stopped": why, and
// then returns an error. The poses CSV is streamed (a row per update, flushed);
// the summary, belief and pictures are each replaced atomically. With `resume`
// the run re-reads the log up to the checkpoint's update, cuts the poses CSV back
// to that update and goes on from the checkpoint's belief, as the run it came
// from would have (refused with a fingerprint field that differs).
Result<LocalizeSummary> RunLocalize(const LocalizeOptions& options,
                                    const ProgressCallback& progress);

}  // namespace amloc

#endif  // AMLOC_ENGINE_APP_LOCALIZE_RUN_H_
