// The adaptive belief's tiles (engine/adaptive) against the dense CPU backend on
// the same belief, in the same run: a spread belief (uniform, every tile active)
// and a concentrated one (a blob of σ = 3 cells and ±5 angle bins). Arguments
// are nx/ny/ntheta; items are the grid's cells.
#include <benchmark/benchmark.h>

#include <cmath>

#include "bench/bench_world.h"
#include "engine/adaptive/sparse_belief.h"
#include "engine/filter/motion_model.h"

namespace amloc::bench {
namespace {

enum class Spread { kUniform, kConcentrated };

// Returns the belief of `spread` over `world`, normalised.
Belief MakeBelief(const BenchWorld& world, Spread spread) {
  const GridMap& grid_map = *world.grid_map;
  const GridGeometry& g = grid_map.geometry;
  if (spread == Spread::kUniform) return UniformBelief(g, grid_map.free.data());
  Belief b(g);
  double total = 0;
  const double cx = g.nx() / 2.0, cy = g.ny() / 2.0;
  for (int it = g.ntheta() / 2 - 5; it <= g.ntheta() / 2 + 5; ++it) {
    for (int iy = 0; iy < g.ny(); ++iy) {
      for (int ix = 0; ix < g.nx(); ++ix) {
        const double d2 = (ix - cx) * (ix - cx) + (iy - cy) * (iy - cy);
        if (!grid_map.IsFree(ix, iy) || d2 > 144) continue;
        b.At(it, iy, ix) = static_cast<float>(std::exp(-d2 / 18));
        total += b.At(it, iy, ix);
      }
    }
  }
  for (std::size_t i = 0; i < g.padded_size(); ++i) b.data()[i] /= static_cast<float>(total);
  return b;
}

const BenchWorld& WorldOf(const benchmark::State& state) {
  return GetBenchWorld(static_cast<int>(state.range(0)), static_cast<int>(state.range(1)),
                       static_cast<int>(state.range(2)));
}

MotionPlan StepPlan(const BenchWorld& world) {
  return PlanMotion(IncrementBetween(Pose2{0, 0, 0}, Pose2{0.3, 0.02, 0.087}), OdometryNoise{},
                    world.grid_map->geometry);
}

// Times `update` on the tiles, each time from `spread` (the reload untimed).
template <typename Update>
void TimeTiles(benchmark::State& state, Spread spread, const Update& update) {
  const BenchWorld& world = WorldOf(state);
  auto cache = std::make_shared<TileModelCache>(world.grid_map, world.model->rig, 1ull << 30);
  SparseBelief sparse(cache);
  const Belief start = MakeBelief(world, spread);
  // One untimed update casts the tables of the core tiles and of the ring a motion adds.
  sparse.LoadDense(start);
  update(world, sparse);
  for (auto _ : state) {
    state.PauseTiming();
    sparse.LoadDense(start);
    state.ResumeTiming();
    benchmark::DoNotOptimize(update(world, sparse));
  }
  state.counters["tiles"] = static_cast<double>(sparse.tiles().size());
  state.SetItemsProcessed(
      static_cast<std::int64_t>(state.iterations() * world.grid_map->geometry.cells()));
}

// Times `update` on the dense CPU backend from the same belief.
template <typename Update>
void TimeDense(benchmark::State& state, Spread spread, const Update& update) {
  const BenchWorld& world = WorldOf(state);
  auto backend = MakeBackend(world, false);
  const Belief start = MakeBelief(world, spread);
  for (auto _ : state) {
    state.PauseTiming();
    backend->SetBelief(start);
    state.ResumeTiming();
    benchmark::DoNotOptimize(update(world, *backend));
  }
  state.SetItemsProcessed(
      static_cast<std::int64_t>(state.iterations() * world.grid_map->geometry.cells()));
}

void BM_AdaptiveMotionUpdate(benchmark::State& state, Spread spread) {
  TimeTiles(state, spread, [](const BenchWorld& world, SparseBelief& b) {
    return b.ApplyMotion(StepPlan(world));
  });
}
void BM_DenseMotionUpdate(benchmark::State& state, Spread spread) {
  TimeDense(state, spread, [](const BenchWorld& world, ComputeBackend& b) {
    return b.ApplyMotion(StepPlan(world));
  });
}
void BM_AdaptiveSensorUpdate(benchmark::State& state, Spread spread) {
  TimeTiles(state, spread, [](const BenchWorld& world, SparseBelief& b) {
    return b.ApplyBeams(world.ScanLikelihoods(), 0.0);
  });
}
void BM_DenseSensorUpdate(benchmark::State& state, Spread spread) {
  TimeDense(state, spread, [](const BenchWorld& world, ComputeBackend& b) {
    return b.ApplyBeams(world.ScanLikelihoods());
  });
}

void PaperSize(benchmark::internal::Benchmark* b) {
  b->Args({100, 100, 360})->Args({200, 200, 360})->Unit(benchmark::kMillisecond)->UseRealTime();
}

BENCHMARK_CAPTURE(BM_AdaptiveMotionUpdate, spread, Spread::kUniform)->Apply(PaperSize);
BENCHMARK_CAPTURE(BM_DenseMotionUpdate, spread, Spread::kUniform)->Apply(PaperSize);
BENCHMARK_CAPTURE(BM_AdaptiveMotionUpdate, concentrated, Spread::kConcentrated)->Apply(PaperSize);
BENCHMARK_CAPTURE(BM_DenseMotionUpdate, concentrated, Spread::kConcentrated)->Apply(PaperSize);
BENCHMARK_CAPTURE(BM_AdaptiveSensorUpdate, spread, Spread::kUniform)->Apply(PaperSize);
BENCHMARK_CAPTURE(BM_DenseSensorUpdate, spread, Spread::kUniform)->Apply(PaperSize);
BENCHMARK_CAPTURE(BM_AdaptiveSensorUpdate, concentrated, Spread::kConcentrated)->Apply(PaperSize);
BENCHMARK_CAPTURE(BM_DenseSensorUpdate, concentrated, Spread::kConcentrated)->Apply(PaperSize);

}  // namespace
}  // namespace amloc::bench
