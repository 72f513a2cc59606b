// The files `amloc localize` writes while it runs and at its end: the poses CSV
// (a row per update, flushed), belief pictures, the final belief and the summary.
#ifndef AMLOC_ENGINE_APP_LOCALIZE_OUTPUTS_H_
#define AMLOC_ENGINE_APP_LOCALIZE_OUTPUTS_H_

#include <cstdint>
#include <fstream>
#include <map>
#include <optional>
#include <string>

#include "engine/app/localize_filter.h"
#include "engine/app/localize_run.h"
#include "engine/app/localize_summary.h"
#include "engine/common/pose.h"
#include "engine/common/status.h"
#include "engine/eval/localization_metrics.h"
#include "engine/grid/belief.h"
#include "engine/io/figure.h"
#include "engine/map/grid_map.h"

namespace amloc {

// One update as the poses CSV records it.
struct UpdateRow {
  int step = 0;
  double time = 0;
  Pose2 estimate;  // the robot, world frame
  double entropy = 0;
  StepError error;
  double mode_mass = 0;
  int readings_used = 0;
  int sensor = -1;  // the one beam read, or −1 for every beam
};

// Checks every output before any work: the files can be written, the pictures'
// folder is made (with its parents); errors name the option (e.g. "summary_json").
Status PrepareLocalizeOutputs(const LocalizeOutputs& outputs);

class LocalizeWriter {
 public:
  // Writes what `outputs` asks for; `map_path` and `log_path` go into the belief's sidecar.
  LocalizeWriter(const LocalizeOutputs& outputs, std::string map_path, std::string log_path)
      : outputs_(outputs), map_path_(std::move(map_path)), log_path_(std::move(log_path)) {}

  // Opens the poses CSV (when asked for) and writes its header; resuming a run,
  // cuts it back to its first `resume_bytes` bytes instead and appends.
  Status Open(std::optional<std::uint64_t> resume_bytes = std::nullopt);
  // Returns the bytes of the poses CSV so far (0 when not asked for).
  std::uint64_t poses_bytes() const { return poses_bytes_; }
  // Appends `row` to the poses CSV and flushes it.
  Status AddUpdate(const UpdateRow& row);
  // Returns whether the picture of update `step` is due while the run goes on.
  bool PictureDue(int step) const;
  // Writes the belief picture of update `step` with the truth and estimate (grid
  // frame) under `caption`.
  Status WritePicture(int step, const Belief& belief, const GridMap& grid_map,
                      const std::optional<Pose2>& truth, const Pose2& estimate,
                      const std::string& caption);
  // Writes the final belief of `run` (when asked for; belief_files.h) and the
  // summary; every output is attempted even when one fails, and the first
  // failure is returned.
  Status Finish(const LocalizeSummary& summary, LocalizeFilter& run, const GridMap& grid_map);

 private:
  // Keeps `figure` of update `step` when the strip shows it.
  void KeepForStrip(int step, const Figure& figure);

  const LocalizeOutputs& outputs_;
  std::string map_path_, log_path_;
  std::map<int, Figure> strip_figures_;  // by update; the last picture under 0
  std::ofstream poses_;
  std::uint64_t poses_bytes_ = 0;
};

}  // namespace amloc

#endif  // AMLOC_ENGINE_APP_LOCALIZE_OUTPUTS_H_
