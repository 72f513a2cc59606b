// `amloc study kidnap`: the kidnapped robot on a real log. Two pieces of a CARMEN
// log are spliced with continuous odometry (the robot is carried away unseen),
// and the spliced log is localized once per recovery share (the uniform share
// mixed into the belief each update), each share a run of its own.
#ifndef AMLOC_ENGINE_APP_KIDNAP_STUDY_H_
#define AMLOC_ENGINE_APP_KIDNAP_STUDY_H_

#include <optional>
#include <string>
#include <vector>

#include "engine/app/kidnap_assembly.h"
#include "engine/app/localize_run.h"
#include "engine/app/shard.h"
#include "engine/app/study_progress.h"
#include "engine/common/status.h"
#include "engine/log/log_surgery.h"

namespace amloc {

struct KidnapStudyOptions {
  LocalizeOptions base;               // the log to splice, map, grid, sensor, tolerance
  SpliceSpec splice;                  // the two pieces, scans [begin, end) each
  std::vector<double> recoveries;     // the shares compared, in [0, 1]: run r has the r-th
  std::string out_dir;                // kidnapped.log and each run's files go here
  std::optional<ShardRequest> shard;  // set: run this shard's shares only (shard.h)
};

// Writes the spliced log into out_dir (kidnapped.log) and localizes it with each
// recovery share: recovery_ε.csv (poses), recovery_ε.json (the run's summary,
// its log named "kidnapped.log", relative to out_dir) and a record per run
// (run_NN.json). Returns, unsharded, every run's outcome
// (the records read back); sharded, the splice step and no runs. Errors: an
// unreadable or too short log, a share outside [0, 1] or given twice, more shards
// than shares, an output that cannot be written.
Result<KidnapStudyResult> RunKidnapStudy(const KidnapStudyOptions& options,
                                         const StudyProgressCallback& progress);

}  // namespace amloc

#endif  // AMLOC_ENGINE_APP_KIDNAP_STUDY_H_
