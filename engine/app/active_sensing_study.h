// `amloc study active-sensing`: the active-sensing replay on a real log (the
// paper's Figs. 15–16 on real data): one beam of each scan chosen by minimum
// expected entropy or at random, from several start scans.
#ifndef AMLOC_ENGINE_APP_ACTIVE_SENSING_STUDY_H_
#define AMLOC_ENGINE_APP_ACTIVE_SENSING_STUDY_H_

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "engine/app/localize_run.h"
#include "engine/app/study_progress.h"
#include "engine/common/status.h"
#include "engine/eval/statistics.h"

namespace amloc {

struct ActiveSensingStudyOptions {
  LocalizeOptions base;          // the grid, sensor and model; sensing_method for "entropy"
  int runs = 4;                  // replays per policy, each from its own start scan
  int readings = 60;             // updates (one beam each) per replay
  std::vector<int> start_scans;  // 0-based; empty = `runs` starts spread over the log
  std::string out_dir;
};

// One policy's replays: mean ± std curves against the number of readings.
struct PolicyCurves {
  std::string policy;  // "entropy" or "random"
  MeanCurve entropy, error_xy;
  int runs_within_xy_at_end = 0;  // position within tolerance at the last reading
  int runs_with_truth = 0;
};

// What the study found, and the summary.json it wrote.
struct ActiveSensingStudyResult {
  std::vector<int> start_scans;
  int readings = 0;
  std::vector<PolicyCurves> policies;
  nlohmann::json summary;  // as written to summary.json
};

// Replays the log with each policy from every start scan (a fresh uniform prior
// at each) and writes into out_dir active_sensing.csv (policy, run, start_scan,
// reading, entropy, error_xy_m), entropy.png and error_xy.png (mean ± std over
// the runs against the number of readings, like the paper's Figs. 15–16) and
// summary.json (per policy the mean and std curves, per-run first fixes).
// Returns the curves.
Result<ActiveSensingStudyResult> RunActiveSensingStudy(const ActiveSensingStudyOptions& options,
                                                       const StudyProgressCallback& progress);

}  // namespace amloc

#endif  // AMLOC_ENGINE_APP_ACTIVE_SENSING_STUDY_H_
