// The filter's operations at the paper's grid size and larger, each on the CPU
// backend (Highway kernels, all cores) and on the scalar reference backend.
// Arguments are nx/ny/ntheta; items are cells, bytes the belief traffic.
#include <benchmark/benchmark.h>
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <vector>

#include "bench/bench_world.h"
#include "engine/common/aligned_buffer.h"
#include "kernels/belief_kernels.h"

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

// One filter step, the motion update then a 24-sonar scan's update, on a uniform
// belief: what the filter pays per scan, wherever a backend does its renormalisation.
void FilterStep(benchmark::State& state, bool reference) {
  const BenchWorld& world = WorldOf(state);
  auto backend = MakeBackend(world, reference);
  const MotionPlan plan = PlanMotion(IncrementBetween(Pose2{0, 0, 0}, Pose2{0.3, 0.02, 0.087}),
                                     OdometryNoise{}, world.grid_map->geometry);
  const std::vector<BeamLikelihood> beams = world.ScanLikelihoods();
  TimeFromUniform(state, world, *backend, [&] {
    backend->ApplyMotion(plan);
    return backend->ApplyBeams(beams);
  });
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

// The memory floor: one streaming read and one write of a belief-sized buffer, in
// place (Scale by 1, exact), θ slice by θ slice on all cores as the CPU backend
// runs, so every other row can be read as a multiple of it.
void BM_MemoryFloor(benchmark::State& state) {
  const GridGeometry& g = WorldOf(state).grid_map->geometry;
  AlignedBuffer<float> buffer(g.padded_size());
  for (std::size_t i = 0; i < buffer.size(); ++i) buffer[i] = 1.0f / float(1 + i % 97);
  const std::size_t slice = g.slice_stride();
  for (auto _ : state) {
    tbb::parallel_for(tbb::blocked_range<int>(0, g.ntheta(), 1),
                      [&](const tbb::blocked_range<int>& r) {
                        for (int it = r.begin(); it != r.end(); ++it) {
                          kernels::Scale(buffer.data() + it * slice, slice, 1.0f);
                        }
                      });
    benchmark::ClobberMemory();
  }
  const double cells = static_cast<double>(g.padded_size());
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * cells));
  state.SetBytesProcessed(
      static_cast<std::int64_t>(state.iterations() * cells * 2 * sizeof(float)));
  state.counters["cells"] = static_cast<double>(g.cells());
}

void BM_MotionUpdate(benchmark::State& state) { MotionUpdate(state, false); }
void BM_MotionUpdate_Reference(benchmark::State& state) { MotionUpdate(state, true); }
void BM_SensorUpdate(benchmark::State& state) { SensorUpdate(state, false); }
void BM_SensorUpdate_Reference(benchmark::State& state) { SensorUpdate(state, true); }
void BM_FilterStep(benchmark::State& state) { FilterStep(state, false); }
void BM_FilterStep_Reference(benchmark::State& state) { FilterStep(state, true); }
void BM_Normalize(benchmark::State& state) { Normalize(state, false); }
void BM_Normalize_Reference(benchmark::State& state) { Normalize(state, true); }
void BM_Entropy(benchmark::State& state) { Entropy(state, false); }
void BM_Entropy_Reference(benchmark::State& state) { Entropy(state, true); }

// Returns the smallest of the repetitions' times: on a shared machine the least
// disturbed run (`--benchmark_repetitions=N` prints it beside mean and median).
double Fastest(const std::vector<double>& v) { return *std::min_element(v.begin(), v.end()); }

// The paper's 100 × 100 × 360 (3.6 million cells) and four times that.
void GridSizes(benchmark::internal::Benchmark* b) {
  b->Args({100, 100, 360})->Args({200, 200, 360})->ArgNames({"nx", "ny", "ntheta"});
  b->Unit(benchmark::kMillisecond)->UseRealTime()->ComputeStatistics("min", Fastest);
}

BENCHMARK(BM_MemoryFloor)->Apply(GridSizes);
BENCHMARK(BM_MotionUpdate)->Apply(GridSizes);
BENCHMARK(BM_MotionUpdate_Reference)->Apply(GridSizes);
BENCHMARK(BM_SensorUpdate)->Apply(GridSizes);
BENCHMARK(BM_SensorUpdate_Reference)->Apply(GridSizes);
BENCHMARK(BM_FilterStep)->Apply(GridSizes);
BENCHMARK(BM_FilterStep_Reference)->Apply(GridSizes);
BENCHMARK(BM_Normalize)->Apply(GridSizes);
BENCHMARK(BM_Normalize_Reference)->Apply(GridSizes);
BENCHMARK(BM_Entropy)->Apply(GridSizes);
BENCHMARK(BM_Entropy_Reference)->Apply(GridSizes);

}  // namespace
}  // namespace amloc::bench
