// Expected entropy of reading each of the 24 sonars once, three ways, through the
// scheduling layer (ComputeExpectedEntropies) on the CPU backend, at the paper's
// grid size and larger. Arguments are nx/ny/ntheta; items are cells × sensors.
//
// The ring is the B21's with 6.5/63 m range bins, so |S| = |D| = 64. Beliefs are
// the ones each method is meant for: `exact` and `exhaustive` get a random dense
// belief (every free cell holds mass, so nothing is skipped: the worst case);
// `gaussian` gets a concentrated belief of four Gaussian blobs (σ 0.15 m, 5°), the
// case the paper's approximation is for. `exact` on the reference backend (plain
// host loops) runs beside it, so the ratio is meaningful on a noisy machine.
#include <benchmark/benchmark.h>

#include <map>
#include <memory>
#include <random>
#include <tuple>

#include "bench/bench_world.h"
#include "engine/backend/cpu_backend.h"
#include "engine/backend/reference_backend.h"
#include "engine/entropy/entropy_scheduler.h"

namespace amloc::bench {
namespace {

constexpr int kSensors = 24;
constexpr int kRangeBins = 64;

// The bench room with a 64-bin sonar ring and the two beliefs.
struct EntropyWorld {
  const BenchWorld* room = nullptr;
  std::shared_ptr<SensorModel> model;
  Belief dense;         // random values on every free cell
  Belief concentrated;  // four Gaussian blobs
};

Belief RandomDense(const GridMap& grid_map) {
  const GridGeometry& g = grid_map.geometry;
  std::mt19937 rng(1);
  std::uniform_real_distribution<float> value(0.01f, 1.0f);
  Belief b(g);
  for (int it = 0; it < g.ntheta(); ++it) {
    for (int iy = 0; iy < g.ny(); ++iy) {
      for (int ix = 0; ix < g.nx(); ++ix) {
        if (grid_map.IsFree(ix, iy)) b.At(it, iy, ix) = value(rng);
      }
    }
  }
  return b;
}

// Four blobs at fixed fractions of the room, weights 0.4, 0.3, 0.2, 0.1.
Belief FourBlobs(const GridMap& grid_map) {
  const GridGeometry& g = grid_map.geometry;
  const double width = g.nx() * g.xy_res(), height = g.ny() * g.xy_res();
  struct Blob {
    double fx, fy, theta, weight;
  };
  const Blob blobs[] = {
      {0.3, 0.6, 0.5, 0.4}, {0.7, 0.3, 2.0, 0.3}, {0.6, 0.6, 4.0, 0.2}, {0.15, 0.15, 5.5, 0.1}};
  const double sigma_xy = 0.15, sigma_theta = DegreesToRadians(5.0);
  const double norm = 1.0 / (sigma_xy * sigma_xy * sigma_theta);
  Belief b(g);
  for (const Blob& blob : blobs) {
    const double cx = g.origin_x() + blob.fx * width, cy = g.origin_y() + blob.fy * height;
    const int x0 = g.ColumnOf(cx), y0 = g.RowOf(cy), t0 = g.BinOf(blob.theta);
    // ±5σ around the centre; beyond, the float density is negligible.
    const int hxy = static_cast<int>(5 * sigma_xy / g.xy_res()) + 1;
    const int ht = static_cast<int>(5 * sigma_theta / g.theta_res()) + 1;
    for (int dt = -ht; dt <= ht; ++dt) {
      const int it = ((t0 + dt) % g.ntheta() + g.ntheta()) % g.ntheta();
      const double et = WrapAngle(g.BinTheta(it) - blob.theta) / sigma_theta;
      for (int iy = std::max(0, y0 - hxy); iy <= std::min(g.ny() - 1, y0 + hxy); ++iy) {
        const double ey = (g.CellCenterY(iy) - cy) / sigma_xy;
        for (int ix = std::max(0, x0 - hxy); ix <= std::min(g.nx() - 1, x0 + hxy); ++ix) {
          if (!grid_map.IsFree(ix, iy)) continue;
          const double ex = (g.CellCenterX(ix) - cx) / sigma_xy;
          b.At(it, iy, ix) += static_cast<float>(blob.weight * norm *
                                                 std::exp(-0.5 * (ex * ex + ey * ey + et * et)));
        }
      }
    }
  }
  return b;
}

const EntropyWorld& WorldOf(const benchmark::State& state) {
  static std::map<std::tuple<int, int, int>, EntropyWorld> cache;
  const std::tuple<int, int, int> key{static_cast<int>(state.range(0)),
                                      static_cast<int>(state.range(1)),
                                      static_cast<int>(state.range(2))};
  auto found = cache.find(key);
  if (found != cache.end()) return found->second;
  EntropyWorld world;
  world.room = &GetBenchWorld(std::get<0>(key), std::get<1>(key), std::get<2>(key));
  SonarRingSpec spec;
  spec.bin_width = spec.max_range / (kRangeBins - 1);
  world.model = std::make_shared<SensorModel>(
      BuildSensorModel(*world.room->grid_map, MakeSonarRing(spec), BeamModelParams{}));
  world.dense = RandomDense(*world.room->grid_map);
  world.concentrated = FourBlobs(*world.room->grid_map);
  return cache.emplace(key, std::move(world)).first->second;
}

// Runs `method` for all 24 sonars per iteration, on the CPU backend (all cores) or
// the reference backend, from the dense or the concentrated belief.
void ExpectedEntropy(benchmark::State& state, EntropyMethod method, bool reference) {
  const EntropyWorld& world = WorldOf(state);
  const GridMap& grid_map = *world.room->grid_map;
  if (world.model->likelihood.num_bins() != kRangeBins ||
      static_cast<int>(world.model->rig.beams.size()) != kSensors) {
    state.SkipWithError("the sonar ring does not have 24 sensors of 64 range bins");
    return;
  }
  std::unique_ptr<ComputeBackend> backend;
  if (reference) {
    backend = std::make_unique<ReferenceBackend>(world.model->tables, grid_map.free);
  } else {
    backend = std::make_unique<CpuBackend>(world.model->tables, grid_map.free, 0);
  }
  backend->SetBelief(method == EntropyMethod::kGaussian ? world.concentrated : world.dense);
  backend->Normalize();
  EntropyRequest request;
  request.method = method;
  int best = -1;
  // One untimed call first: the CPU backend builds its per-table bin index once
  // per map, not once per decision.
  if (!reference && method == EntropyMethod::kExact) {
    ComputeExpectedEntropies(*backend, grid_map, *world.model, request);
  }
  for (auto _ : state) {
    const EntropyReport report =
        ComputeExpectedEntropies(*backend, grid_map, *world.model, request);
    best = report.best;
    benchmark::DoNotOptimize(best);
  }
  const double cells = static_cast<double>(grid_map.geometry.cells());
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * cells * kSensors));
  state.counters["cells"] = cells;
  state.counters["sensors"] = kSensors;
  state.counters["bins"] = kRangeBins;
  state.counters["best"] = best;
}

void BM_ExpectedEntropyExact(benchmark::State& state) {
  ExpectedEntropy(state, EntropyMethod::kExact, false);
}
void BM_ExpectedEntropyExact_Reference(benchmark::State& state) {
  ExpectedEntropy(state, EntropyMethod::kExact, true);
}
void BM_ExpectedEntropyExhaustive(benchmark::State& state) {
  ExpectedEntropy(state, EntropyMethod::kExhaustive, false);
}
void BM_ExpectedEntropyGaussian(benchmark::State& state) {
  ExpectedEntropy(state, EntropyMethod::kGaussian, false);
}

// The paper's 100 × 100 × 360 (3.6 million cells) and four times that.
void GridSizes(benchmark::internal::Benchmark* b) {
  b->Args({100, 100, 360})->Args({200, 200, 360})->ArgNames({"nx", "ny", "ntheta"});
  b->Unit(benchmark::kMillisecond)->UseRealTime();
}

BENCHMARK(BM_ExpectedEntropyExact)->Apply(GridSizes);
BENCHMARK(BM_ExpectedEntropyExact_Reference)->Apply(GridSizes);
// Seconds per iteration at 200 × 200 × 360: one iteration is enough.
BENCHMARK(BM_ExpectedEntropyExhaustive)->Apply(GridSizes)->Iterations(1);
BENCHMARK(BM_ExpectedEntropyGaussian)->Apply(GridSizes);

}  // namespace
}  // namespace amloc::bench
