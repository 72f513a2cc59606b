// One full active-navigation decision at the paper's grid size: fit the mixture,
// P_occ(a) over the target grid (eq. 7), costs by eq. 8, E_a[H] over all
// candidate targets, and the choice of eq. 9. The belief is 12 separated
// Gaussian blobs (σ 1.5 cells, 2 bins) at fixed pseudo-random free poses of the
// synthetic room: a multi-modal belief with as many modes as the mixture keeps.
// The exact P_occ over the significant cells runs beside it as the reference, and
// the lookahead policy's decision (the information rate: the same steps plus
// B_0 and every candidate's travel time) beside eq. 9's.
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <map>
#include <memory>
#include <tuple>

#include "bench/bench_world.h"
#include "engine/nav/active_navigator.h"

namespace amloc::bench {
namespace {

struct DecisionWorld {
  const BenchWorld* world = nullptr;
  Belief belief;
  std::shared_ptr<OccupancyField> field;
};

const DecisionWorld& GetDecisionWorld(const benchmark::State& state) {
  static std::map<std::tuple<int, int, int>, DecisionWorld> cache;
  const auto key =
      std::make_tuple(static_cast<int>(state.range(0)), static_cast<int>(state.range(1)),
                      static_cast<int>(state.range(2)));
  auto found = cache.find(key);
  if (found != cache.end()) return found->second;
  DecisionWorld d;
  d.world = &GetBenchWorld(std::get<0>(key), std::get<1>(key), std::get<2>(key));
  const GridMap& map = *d.world->grid_map;
  const GridGeometry& g = map.geometry;
  d.belief = Belief(g);
  std::uint64_t lcg = 12345;
  const auto next = [&lcg](int n) {
    lcg = lcg * 6364136223846793005ull + 1442695040888963407ull;
    return static_cast<int>((lcg >> 33) % static_cast<std::uint64_t>(n));
  };
  double total = 0;
  for (int blob = 0; blob < 12;) {
    const int cx = next(g.nx()), cy = next(g.ny()), ct = next(g.ntheta());
    if (!map.IsFree(cx, cy)) continue;
    ++blob;
    for (int dt = -6; dt <= 6; ++dt) {
      for (int dy = -4; dy <= 4; ++dy) {
        for (int dx = -4; dx <= 4; ++dx) {
          if (!map.IsFree(cx + dx, cy + dy)) continue;
          const double w = std::exp(-0.5 * ((dx * dx + dy * dy) / 2.25 + dt * dt / 4.0));
          d.belief.At((ct + dt + g.ntheta()) % g.ntheta(), cy + dy, cx + dx) +=
              static_cast<float>(w);
          total += w;
        }
      }
    }
  }
  for (int it = 0; it < g.ntheta(); ++it)
    for (int iy = 0; iy < g.ny(); ++iy)
      for (int ix = 0; ix < g.nx(); ++ix) d.belief.At(it, iy, ix) /= static_cast<float>(total);
  d.field = std::make_shared<OccupancyField>(*d.world->grid_map, OccupancyFieldParams{});
  return cache.emplace(key, std::move(d)).first->second;
}

void Decision(benchmark::State& state, OccupancyMethod method,
              TargetCriterion criterion = TargetCriterion::kEntropyPlusCost, int horizon = 1) {
  const DecisionWorld& d = GetDecisionWorld(state);
  NavParams params;
  params.occupancy_method = method;
  params.criterion = criterion;
  params.rate.horizon = horizon;
  // Every candidate's travel time is computed: no gain counts as too small (the worst case).
  params.rate.min_gain = -std::numeric_limits<double>::infinity();
  double components = 0, evaluated = 0, fit = 0, occ = 0, cost = 0, entropy = 0, by_rate = 0;
  for (auto _ : state) {
    const NavDecision decision = DecideTarget(d.belief, *d.world->grid_map, *d.field,
                                              *d.world->model, OdometryNoise{}, params);
    benchmark::DoNotOptimize(decision.best_objective);
    components = static_cast<double>(decision.mixture.size());
    evaluated = decision.evaluated;
    by_rate = decision.chosen_by == TargetCriterion::kInformationRate ? 1 : 0;
    fit += decision.fit_ms;
    occ += decision.occupancy_ms;
    cost += decision.cost_ms;
    entropy += decision.entropy_ms;
  }
  const double n = static_cast<double>(state.iterations());
  state.counters["components"] = components;
  state.counters["targets_evaluated"] = evaluated;
  state.counters["chosen_by_rate"] = by_rate;
  state.counters["fit_ms"] = fit / n;
  state.counters["pocc_ms"] = occ / n;
  state.counters["cost_ms"] = cost / n;
  state.counters["entropy_ms"] = entropy / n;
  state.counters["cells"] = static_cast<double>(d.world->grid_map->geometry.cells());
}

void BM_ActiveNavigationDecision(benchmark::State& state) {
  Decision(state, OccupancyMethod::kMixture);
}
void BM_ActiveNavigationDecision_ExactOccupancy(benchmark::State& state) {
  Decision(state, OccupancyMethod::kExact);
}
void BM_ActiveNavigationDecision_Lookahead(benchmark::State& state) {
  Decision(state, OccupancyMethod::kMixture, TargetCriterion::kInformationRate);
}
// With every pair of the 8 best targets and a second one rated (--rate-horizon 2).
void BM_ActiveNavigationDecision_LookaheadPairs(benchmark::State& state) {
  Decision(state, OccupancyMethod::kMixture, TargetCriterion::kInformationRate, 2);
}

void Sizes(benchmark::internal::Benchmark* b) {
  b->Args({100, 100, 360})->ArgNames({"nx", "ny", "ntheta"});
  b->Unit(benchmark::kMillisecond)->UseRealTime();
}

BENCHMARK(BM_ActiveNavigationDecision)->Apply(Sizes);
BENCHMARK(BM_ActiveNavigationDecision_ExactOccupancy)->Apply(Sizes);
BENCHMARK(BM_ActiveNavigationDecision_Lookahead)->Apply(Sizes);
BENCHMARK(BM_ActiveNavigationDecision_LookaheadPairs)->Apply(Sizes);

}  // namespace
}  // namespace amloc::bench
