// The outcome of `amloc study kidnap` read from its per-run records: an
// unsharded study and `merge` both report through this code.
#ifndef AMLOC_ENGINE_APP_KIDNAP_ASSEMBLY_H_
#define AMLOC_ENGINE_APP_KIDNAP_ASSEMBLY_H_

#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "engine/common/status.h"

namespace amloc {

// One recovery share's run over the spliced log.
struct KidnapRun {
  int run = 0;  // 1-based, in the order the shares were given
  double recovery = 0;
  std::optional<double> error_before_m;  // at the last update before the splice
  // The first update from the splice on after which the estimate stays within
  // the xy tolerance to the end; absent when it is not back by the end.
  std::optional<int> back_step;
  std::optional<double> final_error_m;
  double total_s = 0, per_update_ms = 0;  // as this run measured them
  std::string representation;             // what held the belief: "dense" or "adaptive"
};

// What the study found.
struct KidnapStudyResult {
  int splice_step = 0;        // the first update after the robot was carried away
  double tolerance_xy_m = 0;  // what "back within" means
  std::vector<KidnapRun> runs;
};

// Writes `run` to `dir`/RunRecordName(run.run) with exact numbers.
Status WriteKidnapRecord(const std::string& dir, const KidnapRun& run);

// Reads the records of runs 1..`runs` in `dir`; `settings` (the study's, as its
// shards record them) hold `splice_step` and `tolerance_xy_m`. An error names the
// record or setting at fault.
Result<KidnapStudyResult> AssembleKidnapStudy(const std::string& dir, int runs,
                                              const nlohmann::json& settings);

}  // namespace amloc

#endif  // AMLOC_ENGINE_APP_KIDNAP_ASSEMBLY_H_
