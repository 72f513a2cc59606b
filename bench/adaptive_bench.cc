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

auto TilesMotion = [](const BenchWorld& world, SparseBelief& sparse) {
  return sparse.ApplyMotion(StepPlan(world));
};
auto TilesSensor = [](const BenchWorld& world, SparseBelief& sparse) {
  return sparse.ApplyBeams(world.ScanLikelihoods(), 0.0);
};
auto DenseMotion = [](const BenchWorld& world, ComputeBackend& backend) {
  return backend.ApplyMotion(StepPlan(world));
};
auto DenseSensor = [](const BenchWorld& world, ComputeBackend& backend) {
  return backend.ApplyBeams(world.ScanLikelihoods());
};

void BM_AdaptiveMotionUpdate_Spread(benchmark::State& s) {
  TimeTiles(s, Spread::kUniform, TilesMotion);
}
void BM_AdaptiveMotionUpdate_Concentrated(benchmark::State& s) {
  TimeTiles(s, Spread::kConcentrated, TilesMotion);
}
void BM_AdaptiveSensorUpdate_Spread(benchmark::State& s) {
  TimeTiles(s, Spread::kUniform, TilesSensor);
}
void BM_AdaptiveSensorUpdate_Concentrated(benchmark::State& s) {
  TimeTiles(s, Spread::kConcentrated, TilesSensor);
}
void BM_DenseMotionUpdate_Spread(benchmark::State& s) {
  TimeDense(s, Spread::kUniform, DenseMotion);
}
void BM_DenseMotionUpdate_Concentrated(benchmark::State& s) {
  TimeDense(s, Spread::kConcentrated, DenseMotion);
}
void BM_DenseSensorUpdate_Spread(benchmark::State& s) {
  TimeDense(s, Spread::kUniform, DenseSensor);
}
void BM_DenseSensorUpdate_Concentrated(benchmark::State& s) {
  TimeDense(s, Spread::kConcentrated, DenseSensor);
}

void PaperSize(benchmark::internal::Benchmark* b) {
  b->Args({100, 100, 360})->Args({200, 200, 360})->Unit(benchmark::kMillisecond)->UseRealTime();
}

BENCHMARK(BM_AdaptiveMotionUpdate_Spread)->Apply(PaperSize);
BENCHMARK(BM_DenseMotionUpdate_Spread)->Apply(PaperSize);
BENCHMARK(BM_AdaptiveMotionUpdate_Concentrated)->Apply(PaperSize);
BENCHMARK(BM_DenseMotionUpdate_Concentrated)->Apply(PaperSize);
BENCHMARK(BM_AdaptiveSensorUpdate_Spread)->Apply(PaperSize);
BENCHMARK(BM_DenseSensorUpdate_Spread)->Apply(PaperSize);
BENCHMARK(BM_AdaptiveSensorUpdate_Concentrated)->Apply(PaperSize);
BENCHMARK(BM_DenseSensorUpdate_Concentrated)->Apply(PaperSize);

}  // namespace
}  // namespace amloc::bench
