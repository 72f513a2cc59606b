// Studies over recorded logs (`amloc study …`): global localization over a cross
// product of grid resolutions (time, memory and accuracy against the number of
// cells), the active-sensing replay on a real log (the paper's Figs. 15–16 on real
// data), and the log surgery they need: slicing a log at a scan, and splicing two
// pieces of a log with continuous odometry (a kidnapped robot).
#ifndef AMLOC_ENGINE_APP_RESOLUTION_STUDY_H_
#define AMLOC_ENGINE_APP_RESOLUTION_STUDY_H_

#include <functional>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "engine/app/localize_run.h"
#include "engine/common/status.h"

namespace amloc {

// What a study reports while it runs (printing is the caller's).
struct StudyProgress {
  int run = 0;          // 1-based run in progress (a grid, or a policy run)
  int runs = 0;         // runs in the study
  std::string label;    // the run, e.g. "0.2 m x 72"
  int step = 0;         // updates done in this run
  int steps = 0;        // updates expected in this run
  std::string message;  // a warning or a note (a refused grid); else empty
};

using StudyProgressCallback = std::function<void(const StudyProgress&)>;

struct ResolutionStudyOptions {
  LocalizeOptions base;  // map, log, sensor, model, noise, backend, tolerance, limits
  std::vector<double> xy_res;
  std::vector<int> angles;
  std::string out_dir;  // resolutions.csv, summary.json and the plots go here
};

// One grid of the study: a row of resolutions.csv.
struct ResolutionRow {
  double xy_res = 0;
  int angles = 0;
  int nx = 0, ny = 0;
  double cells = 0;
  std::string status = "ok";            // "ok" or "refused"
  std::string note;                     // the refusal's message
  double memory_mb = 0;                 // the filter's estimate: belief, scratch and range tables
  std::optional<double> peak_rss_mb;    // measured over this grid's run
  std::optional<double> per_update_ms;  // mean over the run's updates
  std::optional<double> first_updates_ms;  // mean of updates 2–6 (the belief still spread)
  std::optional<double> model_s, total_s;
  int steps = 0;
  std::optional<int> first_within_step, converged_step;
  std::optional<double> fraction_within_after_first, median_error_xy_m;
  std::optional<double> final_x, final_y, final_theta;  // the last estimate (world)
  std::optional<int> mode_first_collapsed_step;
  std::optional<double> mode_fraction_collapsed_after_first;
};

// Runs global localization (RunLocalize, in this process) on every grid of
// xy_res × angles, smallest first; a grid over the memory limit becomes a row
// marked "refused" with the figure it needs. Writes into out_dir
// resolutions.csv, summary.json (the rows and the fitted log–log slopes of time
// and memory against cells), time_vs_cells.png, memory_vs_cells.png and
// accuracy_vs_resolution.png (mode collapse when the log has no truth). Returns
// the summary. Errors: an unreadable map or log, an output that cannot be written.
Result<nlohmann::json> RunResolutionStudy(const ResolutionStudyOptions& options,
                                          const StudyProgressCallback& progress);

// Returns the least-squares slope of log y against log x over the points where
// both are finite and positive; nullopt with fewer than two distinct x.
std::optional<double> LogLogSlope(const std::vector<double>& x, const std::vector<double>& y);

struct ActiveSensingStudyOptions {
  LocalizeOptions base;          // the grid, sensor and model; sensing_method for "entropy"
  int runs = 4;                  // replays per policy, each from its own start scan
  int readings = 60;             // updates (one beam each) per replay
  std::vector<int> start_scans;  // 0-based; empty = `runs` starts spread over the log
  std::string out_dir;
};

// Replays the log with one beam of each scan chosen by minimum expected entropy
// and at random, from several start scans (a fresh uniform prior at each), and
// writes into out_dir active_sensing.csv (policy, run, start_scan, reading,
// entropy, error_xy_m), entropy.png and error_xy.png (mean ± std over the runs
// against the number of readings, like the paper's Figs. 15–16) and
// summary.json (per policy the mean and std curves, per-run first fixes).
// Returns the summary.
Result<nlohmann::json> RunActiveSensingStudy(const ActiveSensingStudyOptions& options,
                                             const StudyProgressCallback& progress);

// Returns the number of scans of `kind` in the log at `path`.
Result<int> CountLogScans(const std::string& path, LogFormat format, SensorKind kind);

// Writes the lines of the log at `in` (CARMEN or Wean, plain or gzip) that belong
// to scans [first, first + count) of `kind` (count ≤ 0: to the end) to `out` as
// plain text, keeping the PARAM and comment lines of the head; the lines after
// a scan's message (its TRUEPOS, the next odometry) belong to that scan.
Status WriteLogSlice(const std::string& in, SensorKind kind, int first, int count,
                     const std::string& out);

// Two pieces of a CARMEN log: scans [first_begin, first_end) then scans
// [second_begin, second_end), 0-based.
struct SpliceSpec {
  int first_begin = 0, first_end = 0;
  int second_begin = 0, second_end = 0;
};

// Writes a kidnapped-robot log: the first piece as is, then the second with its
// odometry (ODOM, FLASER and ROBOTLASER1 poses, TRUEPOS odometry fields) moved
// rigidly so that it continues from the first piece's last odometry pose and its
// timestamps shifted to follow on, while its TRUEPOS poses stay the real ones.
// Errors: an unreadable log, a piece outside the log, a malformed line.
Status WriteSplicedLog(const std::string& in, const SpliceSpec& spec, const std::string& out);

}  // namespace amloc

#endif  // AMLOC_ENGINE_APP_RESOLUTION_STUDY_H_
