// Each row kernel on one 3.6-million-element row (one thread) beside its scalar
// reference, so the SIMD speed-up of each can be read off one run.
#include <benchmark/benchmark.h>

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
