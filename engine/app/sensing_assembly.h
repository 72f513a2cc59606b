// The outputs of `amloc experiment active-sensing` assembled from per-run
// records: an unsharded run and `merge` both write them through this code, so
// a merged sweep is byte for byte the unsharded one.
#ifndef AMLOC_ENGINE_APP_SENSING_ASSEMBLY_H_
#define AMLOC_ENGINE_APP_SENSING_ASSEMBLY_H_

#include <array>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "engine/app/shard.h"
#include "engine/common/status.h"
#include "engine/eval/statistics.h"
#include "engine/io/figure.h"

namespace amloc {

// What a policy's belief looked like after one reading (or, first, before any).
struct SensingStep {
  int sensor = -1;  // the sonar read; -1 for the uniform prior
  double entropy = 0;
  double l1_xy = 0;
  double l1_theta_deg = 0;
};

// The policies of the experiment, in the order of their records and outputs.
inline constexpr std::array<const char*, 2> kSensingExperimentPolicies{"entropy", "random"};

// How the `entropy` policy's ranking compared with exhaustive at each reading
// (SensingExperimentOptions::validate).
struct RankingValidation {
  std::vector<double> deviation_nats;  // max over the sonars of |method − exhaustive|
  std::vector<bool> fell_back;         // gaussian gave exact's values (EntropyReport::fallback)
};

// One run: per policy (kSensingExperimentPolicies), its steps; index 0 the uniform prior.
struct SensingRunRecord {
  int run = 0;  // 1-based
  std::array<std::vector<SensingStep>, 2> policies;
  RankingValidation validation;  // empty unless validated
};

// One policy's curves, indexed by the number of readings (0: the uniform prior).
struct SensingPolicyCurves {
  std::string policy;                        // "entropy" or "random"
  MeanCurve entropy, l1_xy_m, l1_theta_deg;  // over the runs
};

// What the experiment found, and the summary.json it wrote.
struct SensingExperimentResult {
  std::vector<SensingPolicyCurves> policies;
  nlohmann::json summary;  // as written to summary.json
};

// Writes `record` to `dir`/RunRecordName(record.run) with exact numbers.
Status WriteSensingRecord(const std::string& dir, const SensingRunRecord& record);

// Reads the records of runs 1..`runs` in `dir` and writes there entropy.csv and
// random.csv (run, step, sensor, entropy, l1_xy_m, l1_theta_deg), the plots of
// the mean ± std against the number of readings (entropy, error_xy, error_theta
// as `format`) and summary.json: `settings` and per policy `entropy_mean`,
// `entropy_std`, `l1_xy_mean`, …, and for validated runs `validation` (the
// largest and mean deviation from exhaustive, the gaussian fallbacks). Returns
// the curves.
Result<SensingExperimentResult> AssembleSensingExperiment(const std::string& dir, int runs,
                                                          const nlohmann::json& settings,
                                                          FigureFormat format);

}  // namespace amloc

#endif  // AMLOC_ENGINE_APP_SENSING_ASSEMBLY_H_
