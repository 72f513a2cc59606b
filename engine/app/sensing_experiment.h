// `amloc experiment active-sensing`: the paper's Figs. 15–16. Each run starts
// from a random true pose with a uniform belief while the robot wanders (the same
// motion for both policies within a run); one sonar reading per step is chosen by
// minimum expected entropy or at random; after every reading the entropy of Bel
// and its L1 error Σ_l Bel(l)·‖l − l_true‖ are recorded.
#ifndef AMLOC_ENGINE_APP_SENSING_EXPERIMENT_H_
#define AMLOC_ENGINE_APP_SENSING_EXPERIMENT_H_

#include <cstdint>
#include <functional>
#include <optional>
#include <string>

#include "engine/app/localize_run.h"
#include "engine/app/sensing_assembly.h"
#include "engine/app/shard.h"

namespace amloc {

struct SensingExperimentOptions {
  WorldOptions world;  // map, grid, sonar ring, beam model, odometry noise, backend
  EntropyMethod method = EntropyMethod::kExact;  // of the `entropy` policy
  int runs = 12;
  int steps = 60;  // readings per run
  std::uint64_t seed = 1;
  double step_period_s = 0.5;  // simulated time between readings
  // Each ranking of the `entropy` policy also runs exhaustive beside it; the records
  // and summary say how far `method` deviated and where gaussian fell back to exact.
  bool validate = false;
  std::string out_dir;
  FigureFormat figure_format = FigureFormat::kPng;  // of the plots
  std::optional<ShardRequest> shard;                // set: run this shard's runs only (shard.h)
};

// Progress: run (1-based), policy name, step.
using ExperimentProgress = std::function<void(int run, const std::string& policy, int step)>;

// Runs the experiment and writes into out_dir a record per run (run_NN.json),
// then, unsharded, entropy.csv and random.csv (run, step, sensor, entropy,
// l1_xy_m, l1_theta_deg), plots (figure_format) of the mean ± std against the number of
// readings, and summary.json (`runs`, `steps`, per policy `entropy_mean`,
// `entropy_std`, `l1_xy_mean`, `l1_theta_mean`, … indexed by the number of
// readings, index 0 the uniform prior), returning the curves; sharded, only the
// shard's records and its manifest, returning no curves.
Result<SensingExperimentResult> RunSensingExperiment(const SensingExperimentOptions& options,
                                                     const ExperimentProgress& progress);

}  // namespace amloc

#endif  // AMLOC_ENGINE_APP_SENSING_EXPERIMENT_H_
