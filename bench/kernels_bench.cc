// Each row kernel on one 3.6-million-element row (one thread) beside its scalar
// reference, so the SIMD speed-up of each can be read off one run.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cstdint>
#include <random>
#include <vector>

#include "engine/common/aligned_buffer.h"
#include "kernels/belief_kernels.h"
#include "kernels/reference_kernels.h"

namespace amloc::bench {
namespace {

constexpr std::size_t kElements = 3600000;
constexpr int kTableSize = 66;  // the sonar's range bins

// Read-only inputs (probabilities, log-likelihoods, bins) and one output buffer
// per kernel, so no benchmark changes what another one reads.
struct KernelInputs {
  AlignedBuffer<float> probability{kElements}, log_likelihood{kElements};
  AlignedBuffer<float> belief{kElements}, lookup_sum{kElements}, shifted{kElements};
  AlignedBuffer<std::uint8_t> bins{kElements};
  std::vector<float> table = std::vector<float>(kTableSize);
  KernelInputs() {
    std::mt19937 rng(7);
    std::uniform_real_distribution<float> unit(0.0f, 1.0f);
    for (std::size_t i = 0; i < kElements; ++i) {
      probability[i] = unit(rng) * 1e-6f;
      belief[i] = probability[i];
      log_likelihood[i] = -20.0f * unit(rng);
      bins[i] = static_cast<std::uint8_t>(rng() % kTableSize);
    }
    for (float& t : table) t = -5.0f * unit(rng);
  }
};

KernelInputs& Inputs() {
  static KernelInputs inputs;
  return inputs;
}

void Report(benchmark::State& state, double bytes_per_element) {
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * kElements));
  state.SetBytesProcessed(
      static_cast<std::int64_t>(state.iterations() * kElements * bytes_per_element));
}

template <bool kReference>
void BM_KernelAddLookup(benchmark::State& state) {
  KernelInputs& in = Inputs();
  for (auto _ : state) {
    if (kReference) {
      kernels::reference::AddLookup(in.bins.data(), in.table.data(), kElements,
                                    in.lookup_sum.data());
    } else {
      kernels::AddLookup(in.bins.data(), in.table.data(), kElements, in.lookup_sum.data());
    }
    benchmark::ClobberMemory();
  }
  Report(state, 9);
}

// One sonar scan's log-likelihood on the 3.6-million-element row: 24 beams, each
// reading the bins at its own offset (the ring's 15-slice steps at 100/100/360),
// then the maximum where the belief is positive. Beam by beam: AddLookup per beam
// over 4096-element chunks, then MaxWherePositive (the CPU backend before issue
// 15). Fused: SumLookups, all beams per block of sums in registers.
constexpr int kScanBeams = 24;
constexpr std::size_t kBeamStride = 15 * 11200;  // 15 slices of 100 rows of 112

struct ScanInputs {
  AlignedBuffer<std::uint8_t> bins{kElements + kScanBeams * kBeamStride};
  std::vector<std::vector<float>> tables;
  ScanInputs() {
    std::mt19937 rng(8);
    for (std::size_t i = 0; i < bins.size(); ++i) bins[i] = static_cast<std::uint8_t>(rng() % 64);
    std::uniform_real_distribution<float> unit(0.0f, 1.0f);
    for (int k = 0; k < kScanBeams; ++k) {
      tables.emplace_back(64);
      for (float& t : tables.back()) t = -5.0f * unit(rng);
    }
  }
};

ScanInputs& Scan() {
  static ScanInputs scan;
  return scan;
}

template <bool kFused>
void BM_KernelScanLookups(benchmark::State& state) {
  KernelInputs& in = Inputs();
  ScanInputs& scan = Scan();
  std::vector<const std::uint8_t*> bins;
  std::vector<const float*> tables;
  for (int k = 0; k < kScanBeams; ++k) {
    bins.push_back(scan.bins.data() + k * kBeamStride);
    tables.push_back(scan.tables[k].data());
  }
  float* sums = in.lookup_sum.data();
  constexpr std::size_t kChunk = 4096;
  for (auto _ : state) {
    float best = 0;
    if (kFused) {
      for (std::size_t c = 0; c < kElements; c += kChunk) {
        const std::size_t n = std::min(kChunk, kElements - c);
        std::vector<const std::uint8_t*> at(bins);
        for (auto& b : at) b += c;
        best = std::max(best, kernels::SumLookups(at.data(), tables.data(), kScanBeams, 64, n,
                                                  in.probability.data() + c, sums + c));
      }
    } else {
      for (std::size_t c = 0; c < kElements; c += kChunk) {
        const std::size_t n = std::min(kChunk, kElements - c);
        std::fill(sums + c, sums + c + n, 0.0f);
        for (int k = 0; k < kScanBeams; ++k) {
          kernels::AddLookup(bins[k] + c, tables[k], n, sums + c);
        }
      }
      best = kernels::MaxWherePositive(sums, in.probability.data(), kElements);
    }
    benchmark::DoNotOptimize(best);
    benchmark::ClobberMemory();
  }
  Report(state, kScanBeams + 8);
}

template <bool kReference>
void BM_KernelMultiplyByExp(benchmark::State& state) {
  KernelInputs& in = Inputs();
  for (auto _ : state) {
    if (kReference) {
      kernels::reference::MultiplyByExp(in.belief.data(), in.log_likelihood.data(), kElements,
                                        0.0f);
    } else {
      kernels::MultiplyByExp(in.belief.data(), in.log_likelihood.data(), kElements, 0.0f);
    }
    benchmark::ClobberMemory();
  }
  Report(state, 12);
}

template <bool kReference>
void BM_KernelAddShiftedScaled(benchmark::State& state) {
  KernelInputs& in = Inputs();
  for (auto _ : state) {
    if (kReference) {
      kernels::reference::AddShiftedScaled(in.probability.data(), in.shifted.data(), kElements, 3,
                                           0.25f);
    } else {
      kernels::AddShiftedScaled(in.probability.data(), in.shifted.data(), kElements, 3, 0.25f);
    }
    benchmark::ClobberMemory();
  }
  Report(state, 12);
}

template <bool kReference>
void BM_KernelEntropySum(benchmark::State& state) {
  KernelInputs& in = Inputs();
  for (auto _ : state) {
    benchmark::DoNotOptimize(kReference
                                 ? kernels::reference::EntropySum(in.probability.data(), kElements)
                                 : kernels::EntropySum(in.probability.data(), kElements));
  }
  Report(state, 4);
}

template <bool kReference>
void BM_KernelSum(benchmark::State& state) {
  KernelInputs& in = Inputs();
  for (auto _ : state) {
    benchmark::DoNotOptimize(kReference ? kernels::reference::Sum(in.probability.data(), kElements)
                                        : kernels::Sum(in.probability.data(), kElements));
  }
  Report(state, 4);
}

BENCHMARK_TEMPLATE(BM_KernelAddLookup, false)->Unit(benchmark::kMillisecond);
BENCHMARK_TEMPLATE(BM_KernelAddLookup, true)->Unit(benchmark::kMillisecond);
BENCHMARK_TEMPLATE(BM_KernelScanLookups, false)->Unit(benchmark::kMillisecond);
BENCHMARK_TEMPLATE(BM_KernelScanLookups, true)->Unit(benchmark::kMillisecond);
BENCHMARK_TEMPLATE(BM_KernelMultiplyByExp, false)->Unit(benchmark::kMillisecond);
BENCHMARK_TEMPLATE(BM_KernelMultiplyByExp, true)->Unit(benchmark::kMillisecond);
BENCHMARK_TEMPLATE(BM_KernelAddShiftedScaled, false)->Unit(benchmark::kMillisecond);
BENCHMARK_TEMPLATE(BM_KernelAddShiftedScaled, true)->Unit(benchmark::kMillisecond);
BENCHMARK_TEMPLATE(BM_KernelEntropySum, false)->Unit(benchmark::kMillisecond);
BENCHMARK_TEMPLATE(BM_KernelEntropySum, true)->Unit(benchmark::kMillisecond);
BENCHMARK_TEMPLATE(BM_KernelSum, false)->Unit(benchmark::kMillisecond);
BENCHMARK_TEMPLATE(BM_KernelSum, true)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace amloc::bench
