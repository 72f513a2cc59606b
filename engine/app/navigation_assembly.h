// The outputs of `amloc experiment active-navigation` assembled from per-run
// records: an unsharded run and `merge` both write runs.csv and summary.json
// through this code, so a merged sweep is byte for byte the unsharded one.
#ifndef AMLOC_ENGINE_APP_NAVIGATION_ASSEMBLY_H_
#define AMLOC_ENGINE_APP_NAVIGATION_ASSEMBLY_H_

#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "engine/app/shard.h"
#include "engine/common/pose.h"
#include "engine/common/status.h"

namespace amloc {

// Two policies from the same starts: how their times to success compare run by run.
struct PairedComparison {
  std::string a, b;                           // the policies, in the order they ran
  int both = 0;                               // runs both succeeded in
  int a_faster = 0, b_faster = 0, equal = 0;  // of those
  int only_a = 0, only_b = 0;                 // runs only one of them succeeded in
  // Quartiles of t_a − t_b over the runs both succeeded in (seconds); unset
  // when there are none.
  std::optional<double> difference_q25, difference_median, difference_q75;
};

// One policy's runs.
struct PolicyTally {
  int runs = 0;
  int success = 0;
  std::vector<double> times, distances;  // of the successful runs

  // Returns runs that succeeded / runs (0 without runs).
  double SuccessRate() const;
  // Returns the median time to success, or nullopt when none succeeded.
  std::optional<double> TimeMedian() const;
  // Returns the median distance to success, or nullopt when none succeeded.
  std::optional<double> DistanceMedian() const;
};

// The assembled experiment: each policy's tally, and every pair compared.
struct NavigationTallies {
  std::map<std::string, PolicyTally> policies;  // by name
  std::vector<PairedComparison> paired;         // every pair, in run order
};

// What one policy did from one start: a row of runs.csv, with exact numbers.
struct NavRunRow {
  std::string policy;
  Pose2 start;                   // world; theta in radians
  std::optional<double> time_s;  // set when it succeeded
  double distance_m = 0;
  int scans = 0;
  int decisions = 0;
  double final_entropy = 0;
  double final_mass_near_truth = 0;
};

// One run: a row per policy, in the order the policies ran.
struct NavRunRecord {
  int run = 0;  // 1-based
  std::vector<NavRunRow> rows;
};

// Returns `policies` as summary.json's `policies`: name → {`runs`, `success`,
// `success_rate`, `time_s_median`, `distance_m_median`} (null when none succeeded).
nlohmann::json PoliciesJson(const std::map<std::string, PolicyTally>& policies);

// Returns `paired` as summary.json's `paired`: a list of {`a`, `b`, `both_succeeded`,
// `a_faster`, `b_faster`, `equal`, `only_a`, `only_b`, `time_difference_s`:
// {`q25`, `median`, `q75`}} (null without runs both succeeded in).
nlohmann::json PairedJson(const std::vector<PairedComparison>& paired);

// Writes `record` to `dir`/RunRecordName(record.run) with exact numbers.
Status WriteNavRecord(const std::string& dir, const NavRunRecord& record);

// Reads the records of runs 1..`runs` in `dir` and writes there runs.csv (one
// row per run and policy) and summary.json (`settings` with `policies` and
// `paired` set from the tallies). Returns the tallies.
Result<NavigationTallies> AssembleNavigationExperiment(const std::string& dir, int runs,
                                                       const nlohmann::json& settings);

}  // namespace amloc

#endif  // AMLOC_ENGINE_APP_NAVIGATION_ASSEMBLY_H_
