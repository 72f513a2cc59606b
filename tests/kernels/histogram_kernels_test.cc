// AccumulateHistogram (kernels/histogram_kernels.h) on every SIMD target compiled
// into the binary and supported by this CPU, against the scalar reference in
// reference_kernels.h: the header promises the reference's bits on every target.
#include "kernels/histogram_kernels.h"

#include <catch2/catch.hpp>
#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "hwy/highway.h"
#include "kernels/belief_kernels.h"
#include "kernels/reference_kernels.h"
#include "tests/kernels/for_each_target.h"
#include "tests/kernels/kernel_inputs.h"

namespace amloc::kernels {
namespace {

// Values in (0, 1] with about `zero_fraction` of them zero, some in long runs
// (whole vectors of zero mass, the case the SIMD code skips) and some isolated;
// a few are −0.0f, which must count as zero.
std::vector<float> SparseValues(std::mt19937& rng, std::size_t n, double zero_fraction) {
  std::uniform_real_distribution<float> value(1e-9f, 1.0f);
  std::bernoulli_distribution zero(zero_fraction), negative_zero(0.1);
  std::vector<float> v(n);
  for (std::size_t i = 0; i < n; ++i) {
    v[i] = zero(rng) ? (negative_zero(rng) ? -0.0f : 0.0f) : value(rng);
  }
  // A run of 40 zeros in the middle: at least one whole vector on every target.
  if (n >= 80) {
    for (std::size_t i = n / 2; i < n / 2 + 40; ++i) v[i] = 0.0f;
  }
  return v;
}

// The histogram of the kernel and of the reference, both starting from `start`.
template <typename Bin>
void CheckAgainstReference(const std::vector<Bin>& bins, const std::vector<float>& values,
                           const std::vector<double>& start) {
  std::vector<double> want = start;
  reference::AccumulateHistogram(bins.data(), values.data(), values.size(), want.data());
  ForEachTarget([&] {
    std::vector<double> got = start;
    AccumulateHistogram(bins.data(), values.data(), values.size(), got.data());
    for (std::size_t d = 0; d < want.size(); ++d) {
      INFO("bin " << d << " of " << want.size() << ", n = " << values.size());
      REQUIRE(Bits(got[d]) == Bits(want[d]));
    }
  });
}

TEST_CASE("AccumulateHistogram: a hand-worked example on every target") {
  const std::vector<std::uint8_t> bins8 = {0, 1, 0, 2, 2, 2, 1, 0, 3};
  const std::vector<std::uint16_t> bins16(bins8.begin(), bins8.end());
  const std::vector<float> values = {1, 2, 3, 0, 0.5f, 0.25f, 4, 0, 8};
  // Adds to what the histogram already holds.
  const std::vector<double> want = {10 + 4, 6, 0.75, 8};
  ForEachTarget([&] {
    std::vector<double> h8 = {10, 0, 0, 0}, h16 = {10, 0, 0, 0};
    AccumulateHistogram(bins8.data(), values.data(), values.size(), h8.data());
    AccumulateHistogram(bins16.data(), values.data(), values.size(), h16.data());
    CHECK(h8 == want);
    CHECK(h16 == want);
  });
}

// Checks random bins below `num_bins` and sparse values against the reference at
// every size and zero fraction, the histogram starting at `start` in every bin.
template <typename Bin>
void CheckRandomInputs(std::uint32_t seed, int num_bins, std::vector<double> zero_fractions,
                       double start) {
  std::mt19937 rng(seed);
  for (const std::size_t n : kSizes) {
    for (const double zero_fraction : zero_fractions) {
      INFO("n " << n << ", zero fraction " << zero_fraction);
      const std::vector<Bin> bins = RandomBins<Bin>(rng, n, num_bins);
      const std::vector<float> values = SparseValues(rng, n, zero_fraction);
      CheckAgainstReference(bins, values, std::vector<double>(num_bins, start));
    }
  }
}

TEST_CASE("AccumulateHistogram: uint8 bins match the reference bit for bit on every target") {
  CheckRandomInputs<std::uint8_t>(11, 256, {0.0, 0.5, 0.97, 1.0}, 0.25);
}

TEST_CASE("AccumulateHistogram: uint16 bins match the reference bit for bit on every target") {
  // 1001 bins: indices above 255, so a truncating load of the bins would show.
  CheckRandomInputs<std::uint16_t>(12, 1001, {0.0, 0.5, 0.97}, 0.0);
}

TEST_CASE("AccumulateHistogram: unaligned starts and tails match the reference") {
  std::mt19937 rng(13);
  const std::size_t n = 1000;
  const std::vector<std::uint8_t> bins = RandomBins<std::uint8_t>(rng, n + 64, 64);
  const std::vector<float> values = SparseValues(rng, n + 64, 0.8);
  for (std::size_t start = 0; start < 17; ++start) {
    INFO("start " << start);
    std::vector<double> want(64, 0.0);
    reference::AccumulateHistogram(bins.data() + start, values.data() + start, n, want.data());
    ForEachTarget([&] {
      std::vector<double> got(64, 0.0);
      AccumulateHistogram(bins.data() + start, values.data() + start, n, got.data());
      for (std::size_t d = 0; d < 64; ++d) REQUIRE(Bits(got[d]) == Bits(want[d]));
    });
  }
}

TEST_CASE("AccumulateHistogram: the total mass is the sum of the values") {
  std::mt19937 rng(14);
  const std::size_t n = 4099;
  const std::vector<std::uint8_t> bins = RandomBins<std::uint8_t>(rng, n, 64);
  const std::vector<float> values = SparseValues(rng, n, 0.5);
  double sum = 0;
  for (float v : values) sum += v;
  ForEachTarget([&] {
    std::vector<double> h(64, 0.0);
    AccumulateHistogram(bins.data(), values.data(), n, h.data());
    double total = 0;
    for (double x : h) total += x;
    CHECK(total == Approx(sum).epsilon(1e-12));
  });
}

TEST_CASE("AccumulateAsDouble gives the reference's bits on every target") {
  ForEachTarget([] {
    std::mt19937 rng(6);
    std::uniform_real_distribution<float> value(-1.0f, 1.0f);
    for (std::size_t n : kSizes) {
      INFO("n " << n);
      std::vector<float> values(n);
      std::vector<double> initial(n), sums(n), want(n);
      for (std::size_t i = 0; i < n; ++i) {
        values[i] = value(rng);
        initial[i] = sums[i] = want[i] = 1e3 * value(rng);
      }
      AccumulateAsDouble(values.data(), n, sums.data());
      reference::AccumulateAsDouble(values.data(), n, want.data());
      for (std::size_t i = 0; i < n; ++i) {
        REQUIRE(Bits(sums[i]) == Bits(want[i]));
        REQUIRE(sums[i] == initial[i] + static_cast<double>(values[i]));
      }
    }
  });
}

TEST_CASE("AddGroupSums gives the reference's bits on every target") {
  ForEachTarget([] {
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> value(0.0, 1.0);
    constexpr std::size_t kRows = 40, kBins = 5;
    // Widths below, at and past one and four vectors of every target, and a ring's 24.
    for (std::size_t width : {1, 3, 8, 17, 24, 32, 37}) {
      std::vector<double> rows(kRows * width);
      for (double& v : rows) v = value(rng);
      // Groups of 0 to 6 cells after 3 cells that belong to no group.
      const std::uint32_t first = 3;
      std::vector<std::uint32_t> cells(first);
      std::vector<CellGroup> groups;
      for (int g = 0; g < 12; ++g) {
        for (std::size_t i = rng() % 7; i > 0; --i) cells.push_back(rng() % kRows);
        groups.push_back({static_cast<std::uint32_t>(cells.size()),
                          static_cast<std::uint16_t>(rng() % kBins),
                          static_cast<std::int16_t>(g % 2 ? -1 : 1)});
      }
      INFO("width " << width);
      std::vector<double> sums(kBins * width), want(kBins * width), direct(kBins * width);
      for (std::size_t i = 0; i < sums.size(); ++i) sums[i] = want[i] = direct[i] = value(rng);
      AddGroupSums(rows.data(), width, cells.data(), first, groups.data(), groups.size(),
                   sums.data());
      reference::AddGroupSums(rows.data(), width, cells.data(), first, groups.data(), groups.size(),
                              want.data());
      std::uint32_t begin = first;
      for (const CellGroup& g : groups) {
        for (std::size_t j = 0; j < width; ++j) {
          double acc = 0;
          for (std::uint32_t i = begin; i < g.end; ++i) acc += rows[cells[i] * width + j];
          direct[g.bin * width + j] += g.sign * acc;
        }
        begin = g.end;
      }
      for (std::size_t i = 0; i < sums.size(); ++i) {
        REQUIRE(Bits(sums[i]) == Bits(want[i]));
        REQUIRE(sums[i] == direct[i]);
      }
    }
  });
}

}  // namespace
}  // namespace amloc::kernels
