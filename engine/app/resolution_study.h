// `amloc study resolution`: global localization over a cross product of grid
// resolutions on one log — time, memory and accuracy against the number of cells.
#ifndef AMLOC_ENGINE_APP_RESOLUTION_STUDY_H_
#define AMLOC_ENGINE_APP_RESOLUTION_STUDY_H_

#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "engine/app/localize_run.h"
#include "engine/app/shard.h"
#include "engine/app/study_progress.h"
#include "engine/common/status.h"
#include "engine/io/figure.h"

namespace amloc {

struct ResolutionStudyOptions {
  LocalizeOptions base;  // map, log, sensor, model, noise, backend, tolerance, limits
  std::vector<double> xy_res;
  std::vector<int> angles;
  std::string out_dir;  // resolutions.csv, summary.json and the plots go here
  FigureFormat figure_format = FigureFormat::kPng;  // of the plots
  std::optional<ShardRequest> shard;                // set: run this shard's grids only (shard.h)
};

// One grid of the study: a row of resolutions.csv.
struct ResolutionRow {
  double xy_res = 0;
  int angles = 0;
  int nx = 0, ny = 0;
  double cells = 0;
  bool refused = false;               // the grid was too large to run
  std::string representation;         // what held the belief: "dense" or "adaptive"
  std::string note;                   // the refusal's message
  double memory_mb = 0;               // the filter's estimate: belief, scratch and range tables
  std::optional<double> peak_rss_mb;  // measured over this grid's run
  std::optional<double> first_updates_ms;  // mean of updates 2–6 (the belief still spread)
  // What the grid's run found (empty where it was refused).
  int steps = 0;
  std::optional<LocalizeSummary::Timing> timing;
  LocalizationMetrics metrics;
  ModeCollapse mode;
  std::optional<Pose2> final_pose;  // the last estimate (world)

  // Returns the mean time per update, absent where the grid was refused.
  std::optional<double> per_update_ms() const {
    return timing ? std::optional<double>(timing->per_update_ms) : std::nullopt;
  }

  // Returns "refused" or "ok", as resolutions.csv and the summary say.
  const char* status() const { return refused ? "refused" : "ok"; }
};

// The log–log slopes of time and memory against cells, over the grids that ran
// (absent with fewer than two).
struct ResolutionFits {
  std::optional<double> per_update_ms, first_updates_ms, memory_mb, peak_rss_mb;
};

// What the study found: a row per grid, the fits, and the summary.json it wrote.
struct ResolutionStudyResult {
  std::vector<ResolutionRow> rows;
  ResolutionFits fits;
  int updates_per_grid = 0;
  nlohmann::json summary;  // as written to summary.json
};

// Runs global localization (RunLocalize, in this process) on every grid of
// xy_res × angles, smallest first (grid g is the g-th); a grid over the memory
// limit becomes a row marked "refused" with the figure it needs. Writes into
// out_dir a record per grid (run_NN.json), then, unsharded, resolutions.csv,
// summary.json (the rows and the fitted log–log slopes of time and memory
// against cells), time_vs_cells.png, memory_vs_cells.png and
// accuracy_vs_resolution.png (mode collapse when the log has no truth),
// returning the rows and fits; sharded, only its grids' records and its
// manifest, returning no rows. Errors: an unreadable map or log, an output that
// cannot be written, more shards than grids.
Result<ResolutionStudyResult> RunResolutionStudy(const ResolutionStudyOptions& options,
                                                 const StudyProgressCallback& progress);

}  // namespace amloc

#endif  // AMLOC_ENGINE_APP_RESOLUTION_STUDY_H_
