// The expected-entropy shaders against the ReferenceBackend, by normalized error per
// case, on dense, sparse and peaked beliefs, uint8 and uint16 tables, with double
// reductions and with float partials; and the entropy scheduler on the Vulkan
// backend picks the CPU's best sensor.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <random>

#include "engine/entropy/entropy_scheduler.h"
#include "engine/backend/reference_backend.h"
#include "engine/registry/backend_registry.h"
#include "tests/vulkan/vulkan_test_util.h"

namespace amloc::testing {
namespace {

std::vector<NamedBelief> Beliefs(const SyntheticGrid& grid) {
  return {{"dense", RandomBelief(grid, 17)},
          {"sparse", SparseBelief(grid, 12, 19)},
          {"blob", BlobBelief(grid, grid.geometry.nx() * 0.3, grid.geometry.ny() * 0.5, 1.5)}};
}

// Returns Σ (a − b)² / Σ b² (0 when both are zero).
double Nmse(const std::vector<double>& a, const std::vector<double>& b) {
  double error = 0, norm = 0;
  for (std::size_t i = 0; i < b.size(); ++i) {
    error += (a[i] - b[i]) * (a[i] - b[i]);
    norm += b[i] * b[i];
  }
  if (norm == 0) return error == 0 ? 0.0 : 1.0;
  return error / norm;
}

// A row-stochastic P(s | d) table ([s·bins + d], Σ_s = 1), peaked at s = d.
std::vector<double> Likelihood(int bins, std::uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> unit(0.01, 1.0);
  std::vector<double> p(static_cast<std::size_t>(bins) * bins);
  for (int d = 0; d < bins; ++d) {
    double total = 0;
    for (int s = 0; s < bins; ++s) {
      const double v = unit(rng) * std::exp(-0.5 * (s - d) * (s - d) / 4.0);
      p[s * bins + d] = v;
      total += v;
    }
    for (int s = 0; s < bins; ++s) p[s * bins + d] /= total;
  }
  return p;
}

}  // namespace

TEST_CASE("Vulkan: range histograms match the reference, uint8 and uint16 tables") {
  AMLOC_SKIP_WITHOUT_VULKAN();
  // 64 bins: six offsets run in two batches (the scratch holds four); 301 bins:
  // uint16 tables. Offsets are in [0, ntheta) and beyond (wrapped).
  for (int bins : {64, 301}) {
    const SyntheticGrid grid = MakeSyntheticGrid(bins == 64 ? 29 : 61, 19, 16, bins, 2, 23);
    ReferenceBackend reference(grid.tables, grid.free_mask);
    const std::vector<int> offsets = {0, 3, 15, 7, 9, 20};
    for (bool float_partials : {false, true}) {
      auto vk = MakeVulkan(grid, float_partials);
      REQUIRE(vk->Supports(BackendOp::kRangeHistogram));
      for (const NamedBelief& start : Beliefs(grid)) {
        for (int t = 0; t < 2; ++t) {
          const RangeTable& table = grid.tables->tables[t];
          reference.SetBelief(start.belief);
          vk->SetBelief(start.belief);
          const auto want = reference.RangeHistograms(table, offsets, bins);
          const auto got = vk->RangeHistograms(table, offsets, bins);
          REQUIRE(got.size() == offsets.size());
          for (std::size_t o = 0; o < offsets.size(); ++o) {
            const double nmse = Nmse(got[o], want[o]);
            std::printf("NMSE histogram %-6s bins %d table %d offset %3d %s: %.3g\n",
                        start.name.c_str(), bins, t, offsets[o], Partials(float_partials), nmse);
            INFO(start.name << " bins " << bins << " table " << t << " offset " << offsets[o]);
            CHECK(nmse < 1e-24);
          }
          // One offset alone gives what it gave in a batch (the sums are exact).
          CHECK(vk->RangeHistograms(table, {offsets[2]}, bins)[0] == got[2]);
        }
      }
      REQUIRE(vk->status().ok());
    }
  }
}

TEST_CASE("Vulkan: expected-entropy results repeat bit for bit and keep the belief") {
  AMLOC_SKIP_WITHOUT_VULKAN();
  const SyntheticGrid grid = MakeSyntheticGrid(33, 21, 12, 64, 1, 29);
  const Belief belief = RandomBelief(grid, 31);
  const std::vector<double> likelihood = Likelihood(64, 43);
  std::vector<std::vector<double>> first;
  double first_exhaustive = 0;
  for (int run = 0; run < 3; ++run) {
    auto vk = MakeVulkan(grid, false);
    vk->SetBelief(belief);
    const auto got = vk->RangeHistograms(grid.tables->tables[0], {0, 5, 11}, 64);
    const double exhaustive =
        vk->ExhaustiveExpectedEntropy(grid.tables->tables[0], 5, likelihood, 64);
    if (run == 0) {
      first = got;
      first_exhaustive = exhaustive;
    }
    CHECK(got == first);
    CHECK(exhaustive == first_exhaustive);
    CHECK(Nmse(vk->GetBelief(), belief) == 0.0);
  }
}

TEST_CASE("Vulkan: exhaustive expected entropy matches the reference") {
  AMLOC_SKIP_WITHOUT_VULKAN();
  for (int bins : {64, 301}) {
    const SyntheticGrid grid = MakeSyntheticGrid(bins == 64 ? 29 : 23, 17, 12, bins, 2, 37);
    ReferenceBackend reference(grid.tables, grid.free_mask);
    const std::vector<double> likelihood = Likelihood(bins, 41);
    for (bool float_partials : {false, true}) {
      auto vk = MakeVulkan(grid, float_partials);
      REQUIRE(vk->Supports(BackendOp::kExhaustiveEntropy));
      for (const NamedBelief& start : Beliefs(grid)) {
        for (int offset : {0, 5}) {
          const RangeTable& table = grid.tables->tables[offset == 0 ? 0 : 1];
          reference.SetBelief(start.belief);
          vk->SetBelief(start.belief);
          const double want = reference.ExhaustiveExpectedEntropy(table, offset, likelihood, bins);
          const double got = vk->ExhaustiveExpectedEntropy(table, offset, likelihood, bins);
          const double rel = std::abs(got - want) / std::abs(want);
          std::printf("exhaustive %-6s bins %d offset %d %s: %.12f vs %.12f (rel %.2g)\n",
                      start.name.c_str(), bins, offset, Partials(float_partials), got, want, rel);
          INFO(start.name << " bins " << bins << " offset " << offset << " f32 " << float_partials);
          CHECK(rel < (float_partials ? 1e-5 : 1e-11));
        }
      }
      REQUIRE(vk->status().ok());
    }
  }
}

TEST_CASE("Vulkan: the entropy scheduler on Vulkan picks the CPU's best sensor") {
  AMLOC_SKIP_WITHOUT_VULKAN();
  const RoomWorld world = MakeRoomWorld(36);
  BackendRequest cpu_request;
  cpu_request.kind = BackendKind::kCpu;
  BackendRequest vk_request;
  vk_request.kind = BackendKind::kVulkan;
  vk_request.vulkan_allow_cpu_device = true;
  BackendChoice vk_choice = CreateBackend(vk_request, world.model->tables, world.grid_map->free);
  REQUIRE(vk_choice.kind == BackendKind::kVulkan);
  MarkovFilter cpu(world.grid_map, world.model,
                   CreateBackend(cpu_request, world.model->tables, world.grid_map->free).backend,
                   OdometryNoise{});
  MarkovFilter vk(world.grid_map, world.model, std::move(vk_choice.backend), OdometryNoise{});
  // Beliefs with fewer and fewer modes after single-beam updates (uniform first).
  const std::vector<double> ranges = RoomReadings(world, Pose2{1.2, 1.6, 0.3});
  for (int stage = 0; stage < 4; ++stage) {
    if (stage > 0) {
      cpu.CorrectBeam(stage * 5, ranges[stage * 5]);
      vk.CorrectBeam(stage * 5, ranges[stage * 5]);
    }
    for (EntropyMethod method : {EntropyMethod::kExact, EntropyMethod::kExhaustive}) {
      EntropyRequest request;
      request.method = method;
      // The exhaustive sum is O(|L|·|S|) per sensor: every fourth sensor.
      if (method == EntropyMethod::kExhaustive) request.sensors = {0, 4, 8, 12, 16, 20};
      const EntropyReport a =
          ComputeExpectedEntropies(cpu.backend(), cpu.grid_map(), cpu.model(), request);
      const EntropyReport b =
          ComputeExpectedEntropies(vk.backend(), vk.grid_map(), vk.model(), request);
      std::printf("stage %d %s: best cpu %d vulkan %d on %s\n", stage,
                  EntropyMethodName(method).c_str(), a.best, b.best, b.ran_on.c_str());
      INFO("stage " << stage << " " << EntropyMethodName(method));
      CHECK(b.ran_on.rfind("vulkan ", 0) == 0);
      REQUIRE(a.expected_entropy.size() == b.expected_entropy.size());
      // The same best sensor, unless sensors tie (the uniform belief of a ring):
      // then Vulkan's best must be one of the CPU's tied best.
      std::vector<double> sorted = a.expected_entropy;
      std::sort(sorted.begin(), sorted.end());
      const bool tie = sorted.size() > 1 && sorted[1] - sorted[0] < 1e-9;
      if (!tie) CHECK(a.best == b.best);
      const std::size_t vk_best =
          std::find(b.sensors.begin(), b.sensors.end(), b.best) - b.sensors.begin();
      CHECK(a.expected_entropy[vk_best] - sorted[0] < 1e-9);
      for (std::size_t k = 0; k < a.expected_entropy.size(); ++k) {
        CHECK(std::abs(a.expected_entropy[k] - b.expected_entropy[k]) <
              1e-6 * std::max(1.0, std::abs(a.expected_entropy[k])));
      }
    }
  }
}

}  // namespace amloc::testing
