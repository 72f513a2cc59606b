// `amloc study active-sensing`: the active-sensing replay on a real log (the
// paper's Figs. 15–16 on real data): one beam of each scan chosen by minimum
// expected entropy or at random, from several start scans.
#ifndef AMLOC_ENGINE_APP_ACTIVE_SENSING_STUDY_H_
#define AMLOC_ENGINE_APP_ACTIVE_SENSING_STUDY_H_

#include <optional>
#include <string>
#include <vector>

#include "engine/app/active_sensing_assembly.h"
#include "engine/app/localize_run.h"
#include "engine/app/shard.h"
#include "engine/app/study_progress.h"
#include "engine/common/status.h"

namespace amloc {

struct ActiveSensingStudyOptions {
  LocalizeOptions base;          // the grid, sensor and model; sensing_method for "entropy"
  int runs = 4;                  // replays per policy, each from its own start scan
  int readings = 60;             // updates (one beam each) per replay
  std::vector<int> start_scans;  // 0-based; empty = `runs` starts spread over the log
  std::string out_dir;
  FigureFormat figure_format = FigureFormat::kPng;  // of the plots
  std::optional<ShardRequest> shard;  // set: replay this shard's start scans only (shard.h)
};

// Replays the log with each policy from every start scan (a fresh uniform prior
// at each; run r starts at the r-th) and writes into out_dir a record per run
// (run_NN.json), then, unsharded, active_sensing.csv (policy, run, start_scan,
// reading, entropy, error_xy_m), the plots entropy and error_xy (mean ± std over
// the runs against the number of readings, like the paper's Figs. 15–16) and
// summary.json (per policy the mean and std curves, per-run first fixes),
// returning the curves; sharded, only its records and manifest, returning none.
Result<ActiveSensingStudyResult> RunActiveSensingStudy(const ActiveSensingStudyOptions& options,
                                                       const StudyProgressCallback& progress);

}  // namespace amloc

#endif  // AMLOC_ENGINE_APP_ACTIVE_SENSING_STUDY_H_
