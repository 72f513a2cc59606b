// The outputs of `amloc study active-sensing` assembled from per-run records:
// an unsharded study and `merge` both write them through this code, so a
// merged sharded study is byte for byte the unsharded one.
#ifndef AMLOC_ENGINE_APP_ACTIVE_SENSING_ASSEMBLY_H_
#define AMLOC_ENGINE_APP_ACTIVE_SENSING_ASSEMBLY_H_

#include <array>
#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "engine/common/status.h"
#include "engine/eval/statistics.h"
#include "engine/io/figure.h"

namespace amloc {

// The policies of the study, in the order of their records and outputs.
inline constexpr std::array<const char*, 2> kReplayPolicies{"entropy", "random"};

// One policy's replay from one start scan.
struct ReplayCurves {
  std::vector<double> entropy, error_xy;  // per reading; NaN where there was none
  nlohmann::json run;                     // summary.json's entry for the run
};

// One run of the study: both policies' replays from one start scan.
struct ReplayRecord {
  int run = 0;  // 1-based
  int start_scan = 0;
  std::array<ReplayCurves, 2> policies;  // by kReplayPolicies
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

// Writes `record` to `dir`/RunRecordName(record.run) with exact numbers (NaN as null).
Status WriteReplayRecord(const std::string& dir, const ReplayRecord& record);

// Reads the records of runs 1..`runs` in `dir` and writes there active_sensing.csv
// (policy, run, start_scan, reading, entropy, error_xy_m), the plots entropy and
// error_xy as `format`, and summary.json: `settings` (which hold `readings`,
// `start_scans` and `tolerance`), per policy the runs and the mean and std curves. A plot that
// cannot be written is told to `warn` (the study goes on). Returns the curves.
Result<ActiveSensingStudyResult> AssembleActiveSensingStudy(
    const std::string& dir, int runs, const nlohmann::json& settings, FigureFormat format,
    const std::function<void(const std::string&)>& warn);

}  // namespace amloc

#endif  // AMLOC_ENGINE_APP_ACTIVE_SENSING_ASSEMBLY_H_
