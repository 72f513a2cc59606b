// The filter's operations at the paper's grid size and larger, each on the CPU
// backend (Highway kernels, all cores) and on the scalar reference backend.
// Arguments are nx/ny/ntheta; items are cells, bytes the belief traffic.
#include <benchmark/benchmark.h>

#include "bench/bench_world.h"

namespace amloc::bench {
namespace {

const BenchWorld& WorldOf(const benchmark::State& state) {
  return GetBenchWorld(static_cast<int>(state.range(0)), static_cast<int>(state.range(1)),
                       static_cast<int>(state.range(2)));
}

void ReportCells(benchmark::State& state, const BenchWorld& world, double bytes_per_cell) {
  const double cells = static_cast<double>(world.grid_map->geometry.cells());
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * cells));
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations() * cells * bytes_per_cell));
  state.counters["cells"] = cells;
}

// Times `update` of `backend`, each time from a uniform belief (the reset untimed).
template <typename Update>
void TimeFromUniform(benchmark::State& state, const BenchWorld& world, FilterBackend& backend,
                     const Update& update) {
  for (auto _ : state) {
    state.PauseTiming();
    backend.SetBelief(UniformBelief(world.grid_map->geometry, world.grid_map->free.data()));
    state.ResumeTiming();
    benchmark::DoNotOptimize(update());
  }
  ReportCells(state, world, 2 * sizeof(float));
}

// One odometry step: 0.3 m ahead and a 5° turn, default noise, on a uniform belief.
void MotionUpdate(benchmark::State& state, bool reference) {
  const BenchWorld& world = WorldOf(state);
  auto backend = MakeBackend(world, reference);
  const MotionPlan plan = PlanMotion(IncrementBetween(Pose2{0, 0, 0}, Pose2{0.3, 0.02, 0.087}),
                                     OdometryNoise{}, world.grid_map->geometry);
  TimeFromUniform(state, world, *backend, [&] { return backend->ApplyMotion(plan); });
}

// A 24-sonar scan's update with normalisation, on a uniform belief.
void SensorUpdate(benchmark::State& state, bool reference) {
  const BenchWorld& world = WorldOf(state);
  auto backend = MakeBackend(world, reference);
  const std::vector<BeamLikelihood> beams = world.ScanLikelihoods();
  TimeFromUniform(state, world, *backend, [&] { return backend->ApplyBeams(beams); });
}

void Normalize(benchmark::State& state, bool reference) {
  const BenchWorld& world = WorldOf(state);
  auto backend = MakeBackend(world, reference);
  for (auto _ : state) benchmark::DoNotOptimize(backend->Normalize());
  ReportCells(state, world, 2 * sizeof(float));
}

void Entropy(benchmark::State& state, bool reference) {
  const BenchWorld& world = WorldOf(state);
  auto backend = MakeBackend(world, reference);
  for (auto _ : state) benchmark::DoNotOptimize(backend->Entropy());
  ReportCells(state, world, sizeof(float));
}

void BM_MotionUpdate(benchmark::State& state) { MotionUpdate(state, false); }
void BM_MotionUpdate_Reference(benchmark::State& state) { MotionUpdate(state, true); }
void BM_SensorUpdate(benchmark::State& state) { SensorUpdate(state, false); }
void BM_SensorUpdate_Reference(benchmark::State& state) { SensorUpdate(state, true); }
void BM_Normalize(benchmark::State& state) { Normalize(state, false); }
void BM_Normalize_Reference(benchmark::State& state) { Normalize(state, true); }
void BM_Entropy(benchmark::State& state) { Entropy(state, false); }
void BM_Entropy_Reference(benchmark::State& state) { Entropy(state, true); }

// The paper's 100 × 100 × 360 (3.6 million cells) and four times that.
void GridSizes(benchmark::internal::Benchmark* b) {
  b->Args({100, 100, 360})->Args({200, 200, 360})->ArgNames({"nx", "ny", "ntheta"});
  b->Unit(benchmark::kMillisecond)->UseRealTime();
}

BENCHMARK(BM_MotionUpdate)->Apply(GridSizes);
BENCHMARK(BM_MotionUpdate_Reference)->Apply(GridSizes);
BENCHMARK(BM_SensorUpdate)->Apply(GridSizes);
BENCHMARK(BM_SensorUpdate_Reference)->Apply(GridSizes);
BENCHMARK(BM_Normalize)->Apply(GridSizes);
BENCHMARK(BM_Normalize_Reference)->Apply(GridSizes);
BENCHMARK(BM_Entropy)->Apply(GridSizes);
BENCHMARK(BM_Entropy_Reference)->Apply(GridSizes);

}  // namespace
}  // namespace amloc::bench
