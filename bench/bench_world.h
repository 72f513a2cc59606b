// A synthetic world for benchmarks: a walled room of nx × ny cells at 0.1 m with
// a few obstacles, the B21 sonar ring's range tables on it, and a scan taken
// from a known pose. Built once per grid size and cached.
#ifndef AMLOC_BENCH_BENCH_WORLD_H_
#define AMLOC_BENCH_BENCH_WORLD_H_

#include <memory>
#include <vector>

#include "engine/backend/filter_backend.h"
#include "engine/filter/markov_filter.h"

namespace amloc::bench {

struct BenchWorld {
  std::shared_ptr<GridMap> grid_map;
  std::shared_ptr<SensorModel> model;
  std::vector<double> scan;  // one reading per sonar, as seen from the room's centre
  // Returns the log-likelihood rows of `scan`, one BeamLikelihood per sonar.
  std::vector<BeamLikelihood> ScanLikelihoods() const;
};

// Returns the world for a grid of nx × ny cells and ntheta angles (cached).
const BenchWorld& GetBenchWorld(int nx, int ny, int ntheta);

// Returns a fresh CPU (reference = false) or reference backend over `world`, holding
// the uniform belief.
std::unique_ptr<ComputeBackend> MakeBackend(const BenchWorld& world, bool reference);

}  // namespace amloc::bench

#endif  // AMLOC_BENCH_BENCH_WORLD_H_
