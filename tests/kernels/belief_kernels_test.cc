// Every kernel of belief_kernels.h, on every SIMD target compiled into the binary
// and supported by this CPU, against the scalar reference in reference_kernels.h.
#include "kernels/belief_kernels.h"

#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <random>
#include <set>
#include <string>
#include <vector>

#include "hwy/highway.h"
#include "kernels/reference_kernels.h"
#include "tests/kernels/for_each_target.h"
#include "tests/kernels/kernel_inputs.h"

namespace amloc::kernels {
namespace {

namespace ref = reference;

constexpr double kFloatEps = 1.0 / (1 << 23);            // 2^-23
constexpr double kDoubleEps = 1.0 / 9007199254740992.0;  // 2^-53

std::vector<float> RandomFloats(std::mt19937& rng, std::size_t n, float lo, float hi) {
  std::uniform_real_distribution<float> dist(lo, hi);
  std::vector<float> v(n);
  for (float& x : v) x = dist(rng);
  return v;
}

// Returns n mask bytes, about 30 % of them 0 and the rest odd values in [1, 255].
std::vector<std::uint8_t> RandomMask(std::mt19937& rng, std::size_t n) {
  std::uniform_int_distribution<int> byte(0, 255);
  std::vector<std::uint8_t> mask(n);
  for (auto& m : mask) m = byte(rng) < 80 ? 0 : static_cast<std::uint8_t>(byte(rng) | 1);
  return mask;
}

// Sets about `fraction` of the elements to zero.
void SprinkleZeros(std::mt19937& rng, std::vector<float>& v, double fraction) {
  std::bernoulli_distribution zero(fraction);
  for (float& x : v) {
    if (zero(rng)) x = 0.0f;
  }
}

TEST_CASE("dispatch switches to each compiled target and back") {
  const std::vector<std::int64_t> targets = hwy::SupportedAndGeneratedTargets();
  REQUIRE_FALSE(targets.empty());
  const std::string best = hwy::TargetName(targets.front());  // lowest bit is best
  CHECK(std::string(ActiveTargetName()) == best);
  std::vector<std::string> seen;
  ForEachTarget([&] { seen.push_back(ActiveTargetName()); });
  CHECK(seen.size() == targets.size());
  CHECK(std::set<std::string>(seen.begin(), seen.end()).size() == seen.size());
  CHECK(std::string(ActiveTargetName()) == best);
}

TEST_CASE("AddShiftedScaled matches the reference for every shift") {
  std::mt19937 rng(1);
  ForEachTarget([&] {
    for (const std::size_t n : kSizes) {
      const auto sn = static_cast<std::ptrdiff_t>(n);
      const std::vector<float> src = RandomFloats(rng, n, -1.0f, 1.0f);
      const std::vector<float> dst0 = RandomFloats(rng, n, -1.0f, 1.0f);
      const float weight = RandomFloats(rng, 1, 0.01f, 2.0f)[0];
      const std::ptrdiff_t shifts[] = {-sn - 5, -sn, -sn + 1, -17,    -7, -1,    0,
                                       1,       3,   16,      sn - 1, sn, sn + 9};
      for (const std::ptrdiff_t shift : shifts) {
        INFO("n " << n << " shift " << shift);
        std::vector<float> got = dst0;
        std::vector<float> want = dst0;
        AddShiftedScaled(src.data(), got.data(), n, shift, weight);
        ref::AddShiftedScaled(src.data(), want.data(), n, shift, weight);
        for (std::ptrdiff_t i = 0; i < sn; ++i) {
          INFO("i " << i);
          const std::ptrdiff_t j = i - shift;
          if (j < 0 || j >= sn) {
            REQUIRE(Bits(got[i]) == Bits(dst0[i]));  // outside the valid range: untouched
          } else {
            // A fused multiply-add rounds once, the reference twice.
            const double bound =
                2 * kFloatEps * (std::fabs(dst0[i]) + std::fabs(weight * src[j])) + 1e-38;
            REQUIRE(std::fabs(double(got[i]) - double(want[i])) <= bound);
          }
        }
      }
    }
  });
}

TEST_CASE("AddShiftedScaled with a delta source moves the delta") {
  ForEachTarget([] {
    std::vector<float> src(100, 0.0f), dst(100, 0.0f);
    src[40] = 1.0f;
    AddShiftedScaled(src.data(), dst.data(), 100, 13, 0.5f);
    AddShiftedScaled(src.data(), dst.data(), 100, -40, 0.25f);
    AddShiftedScaled(src.data(), dst.data(), 100, 60, 9.0f);  // lands past the end
    for (int i = 0; i < 100; ++i) {
      INFO("i " << i);
      CHECK(dst[i] == (i == 53 ? 0.5f : i == 0 ? 0.25f : 0.0f));
    }
  });
}

TEST_CASE("SlidingWeightedSum equals WeightedSum per output, bit for bit") {
  std::mt19937 rng(17);
  ForEachTarget([&] {
    // Up to 16 taps are unrolled, and four or eight outputs load each source once.
    for (const std::size_t taps : {1u, 2u, 3u, 12u, 16u, 17u}) {
      for (const std::size_t outputs : {1u, 3u, 4u, 7u, 8u}) {
        for (const std::size_t n : kSizes) {
          INFO("taps " << taps << " outputs " << outputs << " n " << n);
          std::vector<std::vector<float>> rows(outputs + taps - 1);
          std::vector<const float*> sources;
          for (auto& row : rows) {
            row = RandomFloats(rng, n, 0.0f, 1.0f);
            sources.push_back(row.data());
          }
          const std::vector<float> weights = RandomFloats(rng, taps, 0.0f, 1.0f);
          std::vector<std::vector<float>> got(outputs, std::vector<float>(n, 5.0f));
          std::vector<std::vector<float>> want = got;
          std::vector<float*> dsts, want_dsts;
          for (std::size_t g = 0; g < outputs; ++g) {
            dsts.push_back(got[g].data());
            want_dsts.push_back(want[g].data());
          }
          SlidingWeightedSum(sources.data(), weights.data(), taps, outputs, n, dsts.data());
          ref::SlidingWeightedSum(sources.data(), weights.data(), taps, outputs, n,
                                  want_dsts.data());
          for (std::size_t g = 0; g < outputs; ++g) {
            std::vector<const float*> window;
            for (std::size_t j = 0; j < taps; ++j) window.push_back(sources[g + taps - 1 - j]);
            std::vector<float> one(n, -2.0f);
            WeightedSum(window.data(), weights.data(), taps, n, one.data());
            for (std::size_t i = 0; i < n; ++i) {
              INFO("g " << g << " i " << i);
              REQUIRE(Bits(got[g][i]) == Bits(one[i]));
              REQUIRE(std::fabs(double(got[g][i]) - double(want[g][i])) <=
                      4 * kFloatEps * double(taps) * (std::fabs(want[g][i]) + 1e-30));
            }
          }
        }
      }
    }
  });
}

TEST_CASE("ShiftedWeightedSum equals zeroing and AddShiftedScaled per tap, bit for bit") {
  std::mt19937 rng(15);
  ForEachTarget([&] {
    for (const std::size_t n : kSizes) {
      const auto sn = static_cast<std::ptrdiff_t>(n);
      const std::vector<float> src = RandomFloats(rng, n, 0.0f, 1.0f);
      // Contiguous taps as the motion kernels have, and scattered ones past both ends.
      const std::vector<std::vector<std::ptrdiff_t>> tap_sets = {
          {-1, 0, 1}, {3, 4, 5, 6}, {-sn - 2, -7, 0, 2, 17, sn, sn + 3}, {}};
      for (const auto& shifts : tap_sets) {
        INFO("n " << n << " taps " << shifts.size());
        const std::vector<float> weights = RandomFloats(rng, shifts.size(), 0.01f, 1.0f);
        std::vector<float> got(n, 9.0f), chained(n, 0.0f), want(n, -1.0f);
        ShiftedWeightedSum(src.data(), n, shifts.data(), weights.data(), shifts.size(), n,
                           got.data());
        for (std::size_t k = 0; k < shifts.size(); ++k) {
          AddShiftedScaled(src.data(), chained.data(), n, shifts[k], weights[k]);
        }
        ref::ShiftedWeightedSum(src.data(), n, shifts.data(), weights.data(), shifts.size(), n,
                                want.data());
        for (std::size_t i = 0; i < n; ++i) {
          INFO("i " << i);
          REQUIRE(Bits(got[i]) == Bits(chained[i]));
          // Fused multiply-adds round once per term, the reference twice.
          REQUIRE(std::fabs(double(got[i]) - double(want[i])) <=
                  4 * kFloatEps * double(shifts.size()) * (std::fabs(want[i]) + 1e-30));
        }
      }
    }
  });
}

TEST_CASE("ShiftedWeightedSum with a shorter source and many taps matches the reference") {
  std::mt19937 rng(16);
  ForEachTarget([&] {
    for (const std::size_t n_src : {std::size_t{0}, std::size_t{5}, std::size_t{100}}) {
      for (const std::size_t count : {std::size_t{1}, std::size_t{12}, std::size_t{70}}) {
        const std::size_t n = n_src + 16;
        INFO("n_src " << n_src << " taps " << count);
        const std::vector<float> src = RandomFloats(rng, n_src, 0.0f, 1.0f);
        std::vector<std::ptrdiff_t> shifts(count);
        for (std::size_t k = 0; k < count; ++k) shifts[k] = std::ptrdiff_t(k) - 30;
        const std::vector<float> weights = RandomFloats(rng, count, 0.01f, 1.0f);
        std::vector<float> got(n, 9.0f), want(n, -1.0f);
        ShiftedWeightedSum(src.data(), n_src, shifts.data(), weights.data(), count, n, got.data());
        ref::ShiftedWeightedSum(src.data(), n_src, shifts.data(), weights.data(), count, n,
                                want.data());
        for (std::size_t i = 0; i < n; ++i) {
          INFO("i " << i);
          REQUIRE(std::fabs(double(got[i]) - double(want[i])) <=
                  4 * kFloatEps * double(count) * (std::fabs(want[i]) + 1e-30));
        }
      }
    }
  });
}

TEST_CASE("WeightedSum matches the reference, overwrites dst, and chains multiply-adds") {
  std::mt19937 rng(11);
  ForEachTarget([&] {
    // Counts up to 16 are unrolled at compile time; more take the loop.
    for (std::size_t count = 0; count <= 17; ++count) {
      for (std::size_t n : kSizes) {
        std::vector<std::vector<float>> rows(count);
        std::vector<const float*> sources;
        for (auto& row : rows) {
          row = RandomFloats(rng, n, 0.0f, 1.0f);
          sources.push_back(row.data());
        }
        const std::vector<float> weights = RandomFloats(rng, count, 0.0f, 1.0f);
        std::vector<float> got(n, 123.0f), chained(n, 0.0f), want(n, -5.0f);
        WeightedSum(sources.data(), weights.data(), count, n, got.data());
        for (std::size_t k = 0; k < count; ++k) {
          AddShiftedScaled(sources[k], chained.data(), n, 0, weights[k]);
        }
        ref::WeightedSum(sources.data(), weights.data(), count, n, want.data());
        INFO("count " << count << " n " << n);
        for (std::size_t i = 0; i < n; ++i) {
          REQUIRE(Bits(got[i]) == Bits(chained[i]));
          // Fused multiply-adds round once per term instead of twice.
          REQUIRE(got[i] == Approx(want[i]).epsilon(4 * count * kFloatEps).margin(1e-30));
        }
      }
    }
  });
}

TEST_CASE("ApplyMask zeroes exactly the masked elements") {
  std::mt19937 rng(2);
  ForEachTarget([&] {
    for (const std::size_t n : kSizes) {
      INFO("n " << n);
      const std::vector<std::uint8_t> mask = RandomMask(rng, n);
      std::vector<float> got = RandomFloats(rng, n, -1.0f, 1.0f);
      std::vector<float> want = got;
      ApplyMask(got.data(), mask.data(), n);
      ref::ApplyMask(want.data(), mask.data(), n);
      for (std::size_t i = 0; i < n; ++i) REQUIRE(Bits(got[i]) == Bits(want[i]));
    }
  });
}

TEST_CASE("Scale matches the reference bit for bit") {
  std::mt19937 rng(3);
  ForEachTarget([&] {
    for (const std::size_t n : kSizes) {
      INFO("n " << n);
      std::vector<float> got = RandomFloats(rng, n, -10.0f, 10.0f);
      std::vector<float> want = got;
      Scale(got.data(), n, 1.0f / 3.0f);
      ref::Scale(want.data(), n, 1.0f / 3.0f);
      for (std::size_t i = 0; i < n; ++i) REQUIRE(Bits(got[i]) == Bits(want[i]));
    }
  });
}

TEST_CASE("Sum matches the reference within n·2^-53 and repeats bit for bit") {
  std::mt19937 rng(4);
  ForEachTarget([&] {
    for (const std::size_t n : kSizes) {
      for (const bool mixed_sign : {false, true}) {
        INFO("n " << n << " mixed sign " << mixed_sign);
        // One element of slack in front lets the same values sit at another address.
        std::vector<float> buf = RandomFloats(rng, n + 1, mixed_sign ? -1.0f : 0.0f, 1.0f);
        buf[0] = 0.0f;
        if (n > 2) buf[n / 2] = 3e7f;  // dynamic range: float accumulation would lose it
        const float* row = buf.data() + 1;
        double abs_sum = 0.0;
        for (std::size_t i = 0; i < n; ++i) abs_sum += std::fabs(row[i]);
        const double got = Sum(row, n);
        const double want = ref::Sum(row, n);
        REQUIRE(std::fabs(got - want) <= 2.0 * double(n + 1) * kDoubleEps * abs_sum);
        REQUIRE(Bits(Sum(row, n)) == Bits(got));
        std::vector<float> moved(row, row + n);
        REQUIRE(Bits(Sum(moved.data(), n)) == Bits(got));
      }
    }
  });
}

TEST_CASE("MaskAndSum gives the bits of ApplyMask then Sum, near the reference") {
  std::mt19937 rng(5);
  ForEachTarget([&] {
    for (const std::size_t n : kSizes) {
      INFO("n " << n);
      const std::vector<std::uint8_t> mask = RandomMask(rng, n);
      std::vector<float> fused = RandomFloats(rng, n, 0.0f, 1.0f);
      std::vector<float> apart = fused, reference = fused;
      const double got = MaskAndSum(fused.data(), mask.data(), n);
      ApplyMask(apart.data(), mask.data(), n);
      REQUIRE(Bits(got) == Bits(Sum(apart.data(), n)));
      for (std::size_t i = 0; i < n; ++i) REQUIRE(Bits(fused[i]) == Bits(apart[i]));
      const double want = ref::MaskAndSum(reference.data(), mask.data(), n);
      REQUIRE(std::fabs(got - want) <= 2.0 * double(n + 1) * kDoubleEps * want);
    }
  });
}

TEST_CASE("Sum of small integers is exact") {
  ForEachTarget([] {
    std::vector<float> row(4099);
    for (std::size_t i = 0; i < row.size(); ++i) row[i] = float(i % 7);
    double want = 0.0;
    for (float x : row) want += x;
    CHECK(Sum(row.data(), row.size()) == want);
    CHECK(Sum(row.data(), 0) == 0.0);
  });
}

TEST_CASE("EntropySum matches the reference within 1e-6 per term") {
  std::mt19937 rng(5);
  ForEachTarget([&] {
    for (const std::size_t n : kSizes) {
      for (const float hi : {1.0f, 1e-3f, 1e-20f}) {
        INFO("n " << n << " values up to " << hi);
        std::vector<float> buf = RandomFloats(rng, n + 1, 0.0f, hi);
        SprinkleZeros(rng, buf, 0.25);
        const float* p = buf.data() + 1;
        double abs_terms = 0.0;
        for (std::size_t i = 0; i < n; ++i) {
          if (p[i] > 0.0f) abs_terms += std::fabs(double(p[i]) * std::log(double(p[i])));
        }
        const double got = EntropySum(p, n);
        const double want = ref::EntropySum(p, n);
        REQUIRE(std::isfinite(got));
        REQUIRE(std::fabs(got - want) <= 1e-6 * abs_terms + 1e-300);
        REQUIRE(Bits(EntropySum(p, n)) == Bits(got));
        std::vector<float> moved(p, p + n);
        REQUIRE(Bits(EntropySum(moved.data(), n)) == Bits(got));
      }
    }
  });
}

TEST_CASE("EntropySum edge cases: zeros; ones; tiny and subnormal values; uniform") {
  ForEachTarget([] {
    for (const std::size_t n : kSizes) {
      INFO("n " << n);
      const std::vector<float> zeros(n, 0.0f);
      CHECK(Bits(EntropySum(zeros.data(), n)) == Bits(0.0));  // 0·ln 0 = 0, no NaN
      const std::vector<float> ones(n, 1.0f);
      CHECK(EntropySum(ones.data(), n) == 0.0);
      if (n == 0) continue;
      // A uniform belief over n cells has entropy ln n.
      const std::vector<float> uniform(n, 1.0f / float(n));
      const double u = double(1.0f / float(n));
      CHECK(std::fabs(EntropySum(uniform.data(), n) - (-double(n) * u * std::log(u))) <=
            1e-6 * double(n) * std::fabs(u * std::log(u)) + 1e-300);
      // Tiny values (a subnormal float too: a normal double once widened), values
      // around kFlushToZero, with zeros between.
      std::vector<float> tiny(n);
      for (std::size_t i = 0; i < n; ++i) {
        const float vals[] = {0.0f, kFlushToZero, 1.2e-38f, 3e-31f, 0.999999f, 0.5f, 1e-40f};
        tiny[i] = vals[i % 7];
      }
      const double want = ref::EntropySum(tiny.data(), n);
      CHECK(std::fabs(EntropySum(tiny.data(), n) - want) <= 1e-6 * std::fabs(want) + 1e-300);
    }
  });
}

// Checks AddLookup of `table` at `bins` onto `sums` against the reference, bit for bit.
template <typename Bin>
void CheckAddLookup(const std::vector<Bin>& bins, const std::vector<float>& table,
                    std::vector<float> sums) {
  std::vector<float> want = sums;
  AddLookup(bins.data(), table.data(), bins.size(), sums.data());
  ref::AddLookup(bins.data(), table.data(), bins.size(), want.data());
  for (std::size_t i = 0; i < bins.size(); ++i) REQUIRE(Bits(sums[i]) == Bits(want[i]));
}

TEST_CASE("AddLookup with 8-bit bins matches the reference bit for bit") {
  std::mt19937 rng(6);
  const std::vector<float> table = RandomFloats(rng, 256, -30.0f, 0.0f);
  ForEachTarget([&] {
    for (const std::size_t n : kSizes) {
      INFO("n " << n);
      std::vector<std::uint8_t> bins = RandomBins<std::uint8_t>(rng, n, 256);
      if (n > 1) bins[0] = 255, bins[n - 1] = 0;
      CheckAddLookup(bins, table, RandomFloats(rng, n, -50.0f, 0.0f));
    }
  });
}

TEST_CASE("AddLookup with 16-bit bins reaches the whole 65536-entry table") {
  std::mt19937 rng(7);
  std::vector<float> table(65536);
  for (std::size_t k = 0; k < table.size(); ++k) table[k] = -0.001f * float(k) - 0.5f;
  ForEachTarget([&] {
    for (const std::size_t n : kSizes) {
      INFO("n " << n);
      std::vector<std::uint16_t> bins = RandomBins<std::uint16_t>(rng, n, 65536);
      for (std::size_t i = 0; i < n; i += 3) bins[i] = 65535;  // sign-extension would break
      if (n > 1) bins[1] = 0;
      CheckAddLookup(bins, table, std::vector<float>(n, 1.0f));
    }
  });
}

// Small tables take the in-register permute path: cover every unit boundary, with
// the table allocated at exactly max bin + 1 entries.
template <typename Bin>
void CheckSmallTables(std::mt19937& rng) {
  for (const int entries :
       {1, 2, 4, 5, 8, 9, 15, 16, 17, 31, 32, 33, 48, 63, 64, 65, 96, 100, 127, 128, 129, 200}) {
    const std::vector<float> table = RandomFloats(rng, std::size_t(entries), -30.0f, 0.0f);
    for (const std::size_t n : kSizes) {
      INFO("entries " << entries << " n " << n << " bin bytes " << sizeof(Bin));
      std::vector<Bin> bins = RandomBins<Bin>(rng, n, entries);
      if (n > 0) bins[n / 2] = static_cast<Bin>(entries - 1);
      CheckAddLookup(bins, table, RandomFloats(rng, n, -50.0f, 0.0f));
    }
  }
}

TEST_CASE("AddLookup with small tables matches the reference bit for bit") {
  std::mt19937 rng(10);
  ForEachTarget([&] {
    CheckSmallTables<std::uint8_t>(rng);
    CheckSmallTables<std::uint16_t>(rng);
  });
}

TEST_CASE("MaxWherePositive matches the reference and is −inf without positive weights") {
  std::mt19937 rng(8);
  const float kNegInf = -std::numeric_limits<float>::infinity();
  ForEachTarget([&] {
    for (const std::size_t n : kSizes) {
      INFO("n " << n);
      const std::vector<float> values = RandomFloats(rng, n, -100.0f, -1.0f);
      std::vector<float> weights = RandomFloats(rng, n, -1.0f, 1.0f);
      SprinkleZeros(rng, weights, 0.3);
      CHECK(MaxWherePositive(values.data(), weights.data(), n) ==
            ref::MaxWherePositive(values.data(), weights.data(), n));

      const std::vector<float> zeros(n, 0.0f);
      CHECK(MaxWherePositive(values.data(), zeros.data(), n) == kNegInf);
      const std::vector<float> negative(n, -1.0f);
      CHECK(MaxWherePositive(values.data(), negative.data(), n) == kNegInf);
      // A single positive weight, at each end, in the vector body and the remainder.
      for (const std::size_t k : {std::size_t{0}, n / 2, n - 1}) {
        if (n == 0) break;
        INFO("only weight " << k);
        std::vector<float> one = zeros;
        one[k] = 1e-30f;
        CHECK(MaxWherePositive(values.data(), one.data(), n) == values[k]);
      }
    }
  });
}

// Checks MultiplyByExp against the reference on one input: relative error ≤ 1e-6
// where both are non-zero, disagreement on the flush only right at kFlushToZero,
// and never a NaN, an infinity or a subnormal.
void CheckMultiplyByExp(const std::vector<float>& bel0, const std::vector<float>& log_lik,
                        float offset) {
  const std::size_t n = bel0.size();
  std::vector<float> got = bel0;
  std::vector<float> want = bel0;
  MultiplyByExp(got.data(), log_lik.data(), n, offset);
  ref::MultiplyByExp(want.data(), log_lik.data(), n, offset);
  for (std::size_t i = 0; i < n; ++i) {
    INFO("i " << i << " bel " << bel0[i] << " log_lik " << log_lik[i] << " got " << got[i]
              << " want " << want[i]);
    REQUIRE(std::isfinite(got[i]));
    REQUIRE((got[i] == 0.0f || got[i] >= kFlushToZero));
    if (got[i] != 0.0f && want[i] != 0.0f) {
      REQUIRE(std::fabs(double(got[i]) - double(want[i])) <= 1e-6 * double(want[i]));
    } else if (got[i] != want[i]) {
      REQUIRE(std::max(got[i], want[i]) <= kFlushToZero * (1.0 + 2e-6));
    }
  }
}

TEST_CASE("MultiplyByExp matches the reference on random inputs") {
  std::mt19937 rng(9);
  ForEachTarget([&] {
    for (const std::size_t n : kSizes) {
      for (const float offset : {0.0f, 5.25f, -40.0f}) {
        INFO("n " << n << " offset " << offset);
        std::vector<float> bel = RandomFloats(rng, n, 0.0f, 1.0f);
        SprinkleZeros(rng, bel, 0.1);
        const std::vector<float> log_lik = RandomFloats(rng, n, offset - 120.0f, offset);
        CheckMultiplyByExp(bel, log_lik, offset);
      }
    }
  });
}

TEST_CASE("MultiplyByExp with a scale gives the bits of Scale then MultiplyByExp") {
  std::mt19937 rng(10);
  ForEachTarget([&] {
    for (const std::size_t n : kSizes) {
      for (const float scale : {1.0f, 1.0000001f, 0.9999999f, 1.7f, 3e5f}) {
        INFO("n " << n << " scale " << scale);
        std::vector<float> fused = RandomFloats(rng, n, 0.0f, 1e-5f);
        SprinkleZeros(rng, fused, 0.1);
        const std::vector<float> log_lik = RandomFloats(rng, n, -90.0f, 0.0f);
        std::vector<float> apart = fused, reference = fused;
        MultiplyByExp(fused.data(), log_lik.data(), n, 0.0f, scale);
        Scale(apart.data(), n, scale);
        MultiplyByExp(apart.data(), log_lik.data(), n, 0.0f);
        for (std::size_t i = 0; i < n; ++i) REQUIRE(Bits(fused[i]) == Bits(apart[i]));
        ref::MultiplyByExp(reference.data(), log_lik.data(), n, 0.0f, scale);
        for (std::size_t i = 0; i < n; ++i) {
          if (fused[i] != 0.0f && reference[i] != 0.0f) {
            REQUIRE(std::fabs(double(fused[i]) - double(reference[i])) <=
                    1e-6 * double(reference[i]));
          }
        }
      }
    }
  });
}

TEST_CASE("MultiplyByExp with very negative log-likelihoods and at the flush threshold") {
  const float kInf = std::numeric_limits<float>::infinity();
  const float special[] = {-kInf,  -1e30f, -1000.0f, -200.0f, -104.5f, -88.0f, -87.4f,
                           -87.2f, -80.0f, -69.1f,   -69.0f,  -20.0f,  -1e-7f, 0.0f};
  ForEachTarget([&] {
    for (const std::size_t n : kSizes) {
      INFO("n " << n);
      std::vector<float> bel(n), log_lik(n);
      for (std::size_t i = 0; i < n; ++i) {
        log_lik[i] = special[i % 14];
        bel[i] = (i / 14) % 2 ? 1.0f : 0.75f;
      }
      CheckMultiplyByExp(bel, log_lik, 0.0f);
      // exp(0) = 1: products equal to bel, so bel around kFlushToZero tests the cut.
      for (std::size_t i = 0; i < n; ++i) {
        const float around[] = {kFlushToZero, std::nextafter(kFlushToZero, 0.0f),
                                std::nextafter(kFlushToZero, 1.0f), 2e-30f, 5e-31f};
        bel[i] = around[i % 5];
        log_lik[i] = 0.0f;
      }
      std::vector<float> got = bel;
      MultiplyByExp(got.data(), log_lik.data(), n, 0.0f);
      for (std::size_t i = 0; i < n; ++i) {
        INFO("bel " << bel[i]);
        CHECK(Bits(got[i]) == Bits(bel[i] < kFlushToZero ? 0.0f : bel[i]));
      }
      // Products landing near kFlushToZero through the exponential itself.
      for (std::size_t i = 0; i < n; ++i) {
        bel[i] = 0.5f;
        log_lik[i] = float(std::log(2e-30)) + 1e-5f * float(int(i % 21) - 10);
      }
      CheckMultiplyByExp(bel, log_lik, 0.0f);
    }
  });
}

// Checks SumLookups over `count` random tables of `entries` floats against the
// reference (bit for bit, sums and maximum) and against AddLookup table by table.
template <typename Bin>
void CheckSumLookups(std::mt19937& rng, std::size_t count, int entries, std::size_t n) {
  INFO("count " << count << " entries " << entries << " n " << n << " bin bytes " << sizeof(Bin));
  std::vector<std::vector<float>> tables(count);
  std::vector<std::vector<Bin>> bins(count);
  std::vector<const float*> table_ptrs;
  std::vector<const Bin*> bin_ptrs;
  for (std::size_t k = 0; k < count; ++k) {
    // Exactly `entries` floats, so a read past the end would show in sanitizers.
    tables[k] = RandomFloats(rng, std::size_t(entries), -30.0f, 0.0f);
    bins[k] = RandomBins<Bin>(rng, n, entries);
    if (n > 0) bins[k][(k * 7) % n] = static_cast<Bin>(entries - 1);
    table_ptrs.push_back(tables[k].data());
    bin_ptrs.push_back(bins[k].data());
  }
  std::vector<float> weights = RandomFloats(rng, n, -1.0f, 1.0f);
  SprinkleZeros(rng, weights, 0.3);
  std::vector<float> got(n, 7.0f), want(n, -3.0f), by_table(n, 0.0f);
  const float got_max = SumLookups(bin_ptrs.data(), table_ptrs.data(), count, std::size_t(entries),
                                   n, weights.data(), got.data());
  const float want_max = ref::SumLookups(bin_ptrs.data(), table_ptrs.data(), count,
                                         std::size_t(entries), n, weights.data(), want.data());
  for (std::size_t k = 0; k < count; ++k) {
    AddLookup(bin_ptrs[k], table_ptrs[k], n, by_table.data());
  }
  REQUIRE(Bits(got_max) == Bits(want_max));
  for (std::size_t i = 0; i < n; ++i) {
    INFO("i " << i);
    REQUIRE(Bits(got[i]) == Bits(want[i]));
    REQUIRE(Bits(got[i]) == Bits(by_table[i]));
  }
}

TEST_CASE("SumLookups matches the reference bit for bit on every target") {
  std::mt19937 rng(12);
  ForEachTarget([&] {
    // Counts around the table group (16), entries around every unit boundary.
    for (const std::size_t count : {0u, 1u, 2u, 15u, 16u, 17u, 24u, 33u}) {
      for (const int entries : {1, 16, 17, 32, 33, 64, 65, 100, 128, 129, 256}) {
        for (const std::size_t n : {0u, 1u, 15u, 16u, 17u, 127u, 128u, 129u, 300u, 4099u}) {
          CheckSumLookups<std::uint8_t>(rng, count, entries, n);
        }
      }
    }
    for (const std::size_t count : {1u, 24u}) {
      for (const int entries : {64, 129, 1000}) {
        for (const std::size_t n : {17u, 1000u})
          CheckSumLookups<std::uint16_t>(rng, count, entries, n);
      }
    }
  });
}

TEST_CASE("SumLookups returns −inf without positive weights") {
  ForEachTarget([] {
    const std::vector<float> table(64, -2.0f);
    const std::vector<std::uint8_t> bins(300, 5);
    const float* tables[] = {table.data(), table.data()};
    const std::uint8_t* bin_rows[] = {bins.data(), bins.data()};
    const std::vector<float> zeros(300, 0.0f);
    std::vector<float> sums(300);
    CHECK(SumLookups(bin_rows, tables, 2, 64, 300, zeros.data(), sums.data()) ==
          -std::numeric_limits<float>::infinity());
    CHECK(std::all_of(sums.begin(), sums.end(), [](float s) { return s == -4.0f; }));
  });
}

}  // namespace
}  // namespace amloc::kernels
