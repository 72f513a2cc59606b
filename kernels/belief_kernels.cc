// Highway implementations of the row kernels declared in belief_kernels.h.
//
// foreach_target.h re-includes this file once per SIMD target compiled into the
// binary (AVX3, AVX2, SSE4, SSSE3 and EMU128 on x86-64 with the default policy);
// HWY_DYNAMIC_DISPATCH in the wrappers at the bottom picks the best one the CPU
// supports at run time.
//
// The scan's lookups (AddLookup, SumLookups, MaxWherePositive) are in
// lookup_kernels.cc. Loop shape: a vector loop over whole vectors, then a remainder
// of fewer than one vector. Elementwise kernels whose result is exact per element
// (Scale, ApplyMask, Sum's promotion) finish with plain scalar code,
// which gives the same bits as the vector lanes. Kernels whose vector math differs
// from scalar math (Exp, Log, fused multiply-add) finish with one-lane vectors of
// the same target, so every element of a row gets the same arithmetic. No masked
// tails: in Highway 1.0.3 MaskedLoad on SSE4 reads a whole vector, past the row.

#include "kernels/belief_kernels.h"

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <limits>
#include <type_traits>
#include <utility>

// foreach_target.h must come before highway.h and contrib math, which it
// re-includes once per target.
// clang-format off
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "kernels/belief_kernels.cc"
#include "hwy/foreach_target.h"  // IWYU pragma: keep
#include "hwy/highway.h"
#include "hwy/contrib/math/math-inl.h"
// clang-format on

HWY_BEFORE_NAMESPACE();
namespace amloc::kernels::HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

// Below this argument exp() is subnormal in float. MultiplyByExp stores 0 there
// instead (the product is < kFlushToZero for any |bel| < 8e7), which keeps
// subnormals, and their slow paths, out of the arithmetic.
constexpr float kMinExpArg = -87.3f;

// ---------------------------------------------------------------------------
// AddShiftedScaled

template <class D>
HWY_INLINE void AddShiftedScaledStep(D d, const float* HWY_RESTRICT src, float* HWY_RESTRICT dst,
                                     hn::Vec<D> w) {
  hn::StoreU(hn::MulAdd(w, hn::LoadU(d, src), hn::LoadU(d, dst)), d, dst);
}

void AddShiftedScaled(const float* HWY_RESTRICT src, float* HWY_RESTRICT dst, std::size_t n,
                      std::ptrdiff_t shift, float weight) {
  const auto sn = static_cast<std::ptrdiff_t>(n);
  if (shift >= sn || shift <= -sn) return;  // no i with 0 <= i - shift < n
  // Valid i: [max(0, shift), min(n, n + shift)).
  const std::size_t begin = shift > 0 ? static_cast<std::size_t>(shift) : 0;
  const std::size_t end = shift < 0 ? static_cast<std::size_t>(sn + shift) : n;
  const float* HWY_RESTRICT s = src - shift;  // s[i] = src[i - shift] for valid i

  const hn::ScalableTag<float> d;
  const std::size_t N = hn::Lanes(d);
  const auto w = hn::Set(d, weight);
  std::size_t i = begin;
  // Iterations are independent (no loop-carried dependency), so out-of-order
  // execution overlaps them without manual unrolling.
  for (; i + N <= end; i += N) AddShiftedScaledStep(d, s + i, dst + i, w);
  const hn::CappedTag<float, 1> d1;
  const auto w1 = hn::Set(d1, weight);
  for (; i < end; ++i) AddShiftedScaledStep(d1, s + i, dst + i, w1);
}

// ---------------------------------------------------------------------------
// WeightedSum

template <class D>
HWY_INLINE void WeightedSumStep(D d, const float* const* HWY_RESTRICT sources,
                                const float* HWY_RESTRICT weights, std::size_t count, std::size_t i,
                                float* HWY_RESTRICT dst) {
  auto sum = hn::Zero(d);
  for (std::size_t k = 0; k < count; ++k) {
    sum = hn::MulAdd(hn::Set(d, weights[k]), hn::LoadU(d, sources[k] + i), sum);
  }
  hn::StoreU(sum, d, dst + i);
}

// Calls f(std::integral_constant<std::size_t, count>) when 1 ≤ count ≤ kMaxUnrolled
// and returns whether it did: kernels unroll their taps for the counts the motion
// plans have, so the weights are broadcast once and the loads of successive
// vectors overlap.
constexpr std::size_t kMaxUnrolled = 16;
template <class F, std::size_t... K>
bool WithCountImpl(std::size_t count, F&& f, std::index_sequence<K...>) {
  return ((count == K + 1 ? (f(std::integral_constant<std::size_t, K + 1>{}), true) : false) ||
          ...);
}
template <class F>
bool WithCount(std::size_t count, F&& f) {
  return WithCountImpl(count, f, std::make_index_sequence<kMaxUnrolled>{});
}
// Whether a count passed on by WithCount is known at compile time.
template <class Count>
constexpr bool kUnrolled = !std::is_same_v<Count, std::size_t>;

void WeightedSum(const float* const* HWY_RESTRICT sources, const float* HWY_RESTRICT weights,
                 std::size_t count, std::size_t n, float* HWY_RESTRICT dst) {
  const hn::ScalableTag<float> d;
  const hn::CappedTag<float, 1> d1;
  const std::size_t N = hn::Lanes(d);
  // The sum stays in a register across all sources: each source is read once and
  // dst written once, instead of `count` read-modify-write passes over dst.
  const auto run = [&](auto taps) {
    std::size_t i = 0;
    for (; i + N <= n; i += N) WeightedSumStep(d, sources, weights, taps, i, dst);
    for (; i < n; ++i) WeightedSumStep(d1, sources, weights, taps, i, dst);
  };
  if (!WithCount(count, run)) run(count);
}

// ---------------------------------------------------------------------------
// SlidingWeightedSum

template <class D>
HWY_INLINE void SlidingWeightedSumStep(D d, const float* const* HWY_RESTRICT sources,
                                       const float* HWY_RESTRICT weights, std::size_t taps,
                                       std::size_t outputs, std::size_t i,
                                       float* const* HWY_RESTRICT dsts) {
  for (std::size_t g = 0; g < outputs; ++g) {
    const float* const* window = sources + g + taps - 1;  // window[−j]: tap j
    auto sum = hn::Zero(d);
    for (std::size_t j = 0; j < taps; ++j) {
      sum = hn::MulAdd(hn::Set(d, weights[j]), hn::LoadU(d, *(window - j) + i), sum);
    }
    hn::StoreU(sum, d, dsts[g] + i);
  }
}

// Adds v, the source at window index kM, into output kG's sum when output kG reads
// it (tap j = kG + kTaps − 1 − kM in [0, kTaps)).
template <std::size_t kTaps, std::size_t kOutputs, std::size_t kM, std::size_t kG, class D>
HWY_INLINE void AddIfTapOf(D d, hn::Vec<D> v, const float* HWY_RESTRICT weights, hn::Vec<D>& sum) {
  if constexpr (kG < kOutputs && kM >= kG && kM <= kG + kTaps - 1) {
    sum = hn::MulAdd(hn::Set(d, weights[kG + kTaps - 1 - kM]), v, sum);
  }
}

// kOutputs (4 or 8) outputs of a window of kTaps + kOutputs − 1 sources at one
// vector position, each source loaded once: window index m (m = g + kTaps − 1 − j
// for output g, tap j) runs down from the top, so every output adds its taps in
// order j = 0, 1, …, the bits of SlidingWeightedSumStep.
template <std::size_t kTaps, std::size_t kOutputs, class D, std::size_t... M>
HWY_INLINE void SlidingGroupStep(D d, const float* const* HWY_RESTRICT sources,
                                 const float* HWY_RESTRICT weights, std::size_t i,
                                 float* const* HWY_RESTRICT dsts, std::index_sequence<M...>) {
  static_assert(kOutputs == 4 || kOutputs == 8);
  hn::Vec<D> s0 = hn::Zero(d), s1 = s0, s2 = s0, s3 = s0, s4 = s0, s5 = s0, s6 = s0, s7 = s0;
  const auto add = [&](auto step) {
    constexpr std::size_t m = kTaps + kOutputs - 2 - decltype(step)::value;
    const auto v = hn::LoadU(d, sources[m] + i);
    AddIfTapOf<kTaps, kOutputs, m, 0>(d, v, weights, s0);
    AddIfTapOf<kTaps, kOutputs, m, 1>(d, v, weights, s1);
    AddIfTapOf<kTaps, kOutputs, m, 2>(d, v, weights, s2);
    AddIfTapOf<kTaps, kOutputs, m, 3>(d, v, weights, s3);
    AddIfTapOf<kTaps, kOutputs, m, 4>(d, v, weights, s4);
    AddIfTapOf<kTaps, kOutputs, m, 5>(d, v, weights, s5);
    AddIfTapOf<kTaps, kOutputs, m, 6>(d, v, weights, s6);
    AddIfTapOf<kTaps, kOutputs, m, 7>(d, v, weights, s7);
  };
  (add(std::integral_constant<std::size_t, M>{}), ...);
  hn::StoreU(s0, d, dsts[0] + i);
  hn::StoreU(s1, d, dsts[1] + i);
  hn::StoreU(s2, d, dsts[2] + i);
  hn::StoreU(s3, d, dsts[3] + i);
  if constexpr (kOutputs == 8) {
    hn::StoreU(s4, d, dsts[4] + i);
    hn::StoreU(s5, d, dsts[5] + i);
    hn::StoreU(s6, d, dsts[6] + i);
    hn::StoreU(s7, d, dsts[7] + i);
  }
}

void SlidingWeightedSum(const float* const* HWY_RESTRICT sources, const float* HWY_RESTRICT weights,
                        std::size_t taps, std::size_t outputs, std::size_t n,
                        float* const* HWY_RESTRICT dsts) {
  const hn::ScalableTag<float> d;
  const hn::CappedTag<float, 1> d1;
  const std::size_t N = hn::Lanes(d);
  // The outputs of one vector position share their sources' cache lines, which
  // stay in L1 while every output reads them; four or eight outputs with an
  // unrolled count load each source once.
  const auto run = [&](auto count) {
    std::size_t i = 0;
    if constexpr (kUnrolled<decltype(count)>) {
      constexpr std::size_t kTaps = decltype(count)::value;
      if (outputs == 4) {
        for (; i + N <= n; i += N) {
          SlidingGroupStep<kTaps, 4>(d, sources, weights, i, dsts,
                                     std::make_index_sequence<kTaps + 3>{});
        }
      } else if (outputs == 8) {
        for (; i + N <= n; i += N) {
          SlidingGroupStep<kTaps, 8>(d, sources, weights, i, dsts,
                                     std::make_index_sequence<kTaps + 7>{});
        }
      }
    }
    for (; i + N <= n; i += N) SlidingWeightedSumStep(d, sources, weights, count, outputs, i, dsts);
    for (; i < n; ++i) SlidingWeightedSumStep(d1, sources, weights, count, outputs, i, dsts);
  };
  if (!WithCount(taps, run)) run(taps);
}

// ---------------------------------------------------------------------------
// ShiftedWeightedSum
//
// The set of taps that apply changes only where i crosses shifts[j] or
// n_src + shifts[j]; between those breakpoints every element sums the same taps,
// so each piece is one WeightedSum over the applicable taps.

// Taps handled with stack storage; more go through the one-lane path.
constexpr std::size_t kMaxShiftTaps = 64;

// Clamps v to [0, n].
HWY_INLINE std::size_t ClampTo(std::ptrdiff_t v, std::size_t n) {
  if (v <= 0) return 0;
  return static_cast<std::size_t>(v) < n ? static_cast<std::size_t>(v) : n;
}

void ShiftedWeightedSum(const float* HWY_RESTRICT src, std::size_t n_src,
                        const std::ptrdiff_t* HWY_RESTRICT shifts,
                        const float* HWY_RESTRICT weights, std::size_t count, std::size_t n,
                        float* HWY_RESTRICT dst) {
  const hn::CappedTag<float, 1> d1;
  const auto sn_src = static_cast<std::ptrdiff_t>(n_src);
  if (count > kMaxShiftTaps) {
    for (std::size_t i = 0; i < n; ++i) {
      auto sum = hn::Zero(d1);
      for (std::size_t k = 0; k < count; ++k) {
        const std::ptrdiff_t j = static_cast<std::ptrdiff_t>(i) - shifts[k];
        if (j >= 0 && j < sn_src) {
          sum = hn::MulAdd(hn::Set(d1, weights[k]), hn::LoadU(d1, src + j), sum);
        }
      }
      hn::StoreU(sum, d1, dst + i);
    }
    return;
  }
  std::size_t cuts[2 * kMaxShiftTaps + 2];
  std::size_t num_cuts = 0;
  cuts[num_cuts++] = 0;
  cuts[num_cuts++] = n;
  for (std::size_t k = 0; k < count; ++k) {
    cuts[num_cuts++] = ClampTo(shifts[k], n);
    cuts[num_cuts++] = ClampTo(sn_src + shifts[k], n);
  }
  // Insertion sort: at most 130 entries, usually a dozen.
  for (std::size_t a = 1; a < num_cuts; ++a) {
    const std::size_t v = cuts[a];
    std::size_t b = a;
    for (; b > 0 && cuts[b - 1] > v; --b) cuts[b] = cuts[b - 1];
    cuts[b] = v;
  }
  const float* rows[kMaxShiftTaps];
  float row_weights[kMaxShiftTaps];
  for (std::size_t c = 0; c + 1 < num_cuts; ++c) {
    const std::size_t begin = cuts[c], end = cuts[c + 1];
    if (begin == end) continue;
    std::size_t taps = 0;
    for (std::size_t k = 0; k < count; ++k) {
      // Applies to all of [begin, end) or to none of it.
      const std::ptrdiff_t first = static_cast<std::ptrdiff_t>(begin) - shifts[k];
      if (first < 0 || first >= sn_src) continue;
      rows[taps] = src + first;
      row_weights[taps] = weights[k];
      ++taps;
    }
    WeightedSum(rows, row_weights, taps, end - begin, dst + begin);
  }
}

// ---------------------------------------------------------------------------
// ApplyMask

// Zeroes the elements of row[0 … Lanes(df)) whose mask byte is 0; stores and
// returns them.
template <class DF>
HWY_INLINE hn::Vec<DF> MaskStep(DF df, float* HWY_RESTRICT row,
                                const std::uint8_t* HWY_RESTRICT mask) {
  const hn::RebindToSigned<DF> di;
  const hn::Rebind<std::uint8_t, decltype(di)> d8;  // one byte per float lane
  const auto m = hn::PromoteTo(di, hn::LoadU(d8, mask));
  const auto v =
      hn::IfThenZeroElse(hn::RebindMask(df, hn::Eq(m, hn::Zero(di))), hn::LoadU(df, row));
  hn::StoreU(v, df, row);
  return v;
}

void ApplyMask(float* HWY_RESTRICT row, const std::uint8_t* HWY_RESTRICT mask, std::size_t n) {
  const hn::ScalableTag<float> df;
  const std::size_t N = hn::Lanes(df);
  std::size_t i = 0;
  for (; i + N <= n; i += N) MaskStep(df, row + i, mask + i);
  for (; i < n; ++i) {
    if (mask[i] == 0) row[i] = 0.0f;
  }
}

// ---------------------------------------------------------------------------
// Sum, MaskAndSum

// Returns Σ of n floats in double in a fixed order; block(d, i) returns elements
// i … i + Lanes(d) − 1 widened to double (d a full vector, then one lane for the tail).
template <class Block>
HWY_INLINE double SumInBlocks(std::size_t n, const Block& block) {
  const hn::ScalableTag<double> dd;
  const std::size_t N = hn::Lanes(dd);
  // Four independent accumulators: a double add has 3-4 cycles of latency and two
  // ports issue one each per cycle, so a single chain would run at 1/8 of peak.
  auto acc0 = hn::Zero(dd);
  auto acc1 = hn::Zero(dd);
  auto acc2 = hn::Zero(dd);
  auto acc3 = hn::Zero(dd);
  std::size_t i = 0;
  for (; i + 4 * N <= n; i += 4 * N) {
    acc0 = hn::Add(acc0, block(dd, i));
    acc1 = hn::Add(acc1, block(dd, i + N));
    acc2 = hn::Add(acc2, block(dd, i + 2 * N));
    acc3 = hn::Add(acc3, block(dd, i + 3 * N));
  }
  for (; i + N <= n; i += N) acc0 = hn::Add(acc0, block(dd, i));
  // Fixed combination order: the result depends only on n and the values.
  const auto acc = hn::Add(hn::Add(acc0, acc1), hn::Add(acc2, acc3));
  HWY_ALIGN double lanes[hn::MaxLanes(dd)];
  hn::Store(acc, dd, lanes);
  double total = 0.0;
  for (std::size_t k = 0; k < N; ++k) total += lanes[k];
  const hn::CappedTag<double, 1> d1;
  for (; i < n; ++i) total += hn::GetLane(block(d1, i));
  return total;
}

double Sum(const float* HWY_RESTRICT row, std::size_t n) {
  return SumInBlocks(n, [row](auto d, std::size_t i) {
    const hn::Rebind<float, decltype(d)> df;  // half-width float vector, one per double lane
    return hn::PromoteTo(d, hn::LoadU(df, row + i));
  });
}

double MaskAndSum(float* HWY_RESTRICT row, const std::uint8_t* HWY_RESTRICT mask, std::size_t n) {
  return SumInBlocks(n, [row, mask](auto d, std::size_t i) {
    const hn::Rebind<float, decltype(d)> df;
    return hn::PromoteTo(d, MaskStep(df, row + i, mask + i));
  });
}

// ---------------------------------------------------------------------------
// Scale

void Scale(float* HWY_RESTRICT row, std::size_t n, float factor) {
  const hn::ScalableTag<float> d;
  const std::size_t N = hn::Lanes(d);
  const auto f = hn::Set(d, factor);
  std::size_t i = 0;
  for (; i + N <= n; i += N) hn::StoreU(hn::Mul(hn::LoadU(d, row + i), f), d, row + i);
  for (; i < n; ++i) row[i] *= factor;
}

// ---------------------------------------------------------------------------
// EntropySum

// p·ln p per lane, 0 where p <= 0 (log is evaluated on 1 there). p is a float
// widened to double, never subnormal, so hn::Log's subnormal scaling is left out
// (the same bits).
template <class D>
HWY_INLINE hn::Vec<D> PLogP(D d, hn::Vec<D> p) {
  const auto positive = hn::Gt(p, hn::Zero(d));
  const auto safe = hn::IfThenElse(positive, p, hn::Set(d, 1.0));
  return hn::Mul(safe, hn::impl::Log<D, hn::Vec<D>, /*kAllowSubnormals=*/false>(d, safe));
}

// Adds p·ln p of the float lanes of v, widened to double, to lo (lower half) and
// hi (upper half).
template <class DF, class VD>
HWY_INLINE void AddPLogP(DF /*df*/, hn::Vec<DF> v, VD& lo, VD& hi) {
#if HWY_TARGET == HWY_SCALAR
  (void)hi;
  const hn::Rebind<double, DF> dd;
  lo = hn::Add(lo, PLogP(dd, hn::PromoteTo(dd, v)));
#else
  const hn::Half<DF> dh;
  const hn::Repartition<double, DF> dd;
  lo = hn::Add(lo, PLogP(dd, hn::PromoteTo(dd, hn::LowerHalf(dh, v))));
  hi = hn::Add(hi, PLogP(dd, hn::PromoteTo(dd, hn::UpperHalf(dh, v))));
#endif
}

double EntropySum(const float* HWY_RESTRICT p, std::size_t n) {
  const hn::ScalableTag<float> df;
#if HWY_TARGET == HWY_SCALAR
  const hn::Rebind<double, decltype(df)> dd;
#else
  const hn::Repartition<double, decltype(df)> dd;
#endif
  const std::size_t N = hn::Lanes(df);
  // Four accumulators: the logarithm's latency is hidden by independent chains.
  auto acc0 = hn::Zero(dd), acc1 = hn::Zero(dd), acc2 = hn::Zero(dd), acc3 = hn::Zero(dd);
  std::size_t i = 0;
  for (; i + 2 * N <= n; i += 2 * N) {
    AddPLogP(df, hn::LoadU(df, p + i), acc0, acc1);
    AddPLogP(df, hn::LoadU(df, p + i + N), acc2, acc3);
  }
  for (; i + N <= n; i += N) AddPLogP(df, hn::LoadU(df, p + i), acc0, acc1);
  const auto acc = hn::Add(hn::Add(acc0, acc1), hn::Add(acc2, acc3));
  HWY_ALIGN double lanes[hn::MaxLanes(dd)];
  hn::Store(acc, dd, lanes);
  double total = 0;
  for (std::size_t k = 0; k < hn::Lanes(dd); ++k) total += lanes[k];
  const hn::CappedTag<double, 1> d1;
  for (; i < n; ++i) {
    total += hn::GetLane(PLogP(d1, hn::Set(d1, static_cast<double>(p[i]))));
  }
  return 0.0 - total;  // +0 rather than −0 for an all-zero row
}

// ---------------------------------------------------------------------------
// MultiplyByExp

// Returns exp(x) for x in [kMinExpArg, 0], the same bits as hn::Exp: its range
// reduction and polynomial, but 2^q applied in one multiply (q ≥ −126, so 2^q and
// the result are normal) and no sign or lower-bound handling, which this range
// does not need; 9 of Exp's ~25 operations fewer.
template <class D>
HWY_INLINE hn::Vec<D> ExpNonPositive(D d, hn::Vec<D> x) {
  hn::impl::ExpImpl<float> impl;
  // q = round(x / ln 2) for x <= 0, as Exp computes it.
  const auto q =
      impl.ToInt32(d, hn::MulAdd(x, hn::Set(d, 1.442695040888963407359924681f), hn::Set(d, -0.5f)));
  const auto y = hn::Add(impl.ExpPoly(d, impl.ExpReduce(d, x, q)), hn::Set(d, 1.0f));
  return hn::Mul(y, impl.Pow2I(d, q));
}

// Stores and returns (bel · scale) · exp(log_lik − offset), flushed to zero below
// kFlushToZero.
template <class D>
HWY_INLINE hn::Vec<D> MultiplyByExpStep(D d, float* HWY_RESTRICT bel,
                                        const float* HWY_RESTRICT log_lik, hn::Vec<D> offset,
                                        hn::Vec<D> scale) {
  // Above 0 (outside the contract: cells whose bel is 0 may have any log_lik) the
  // argument is clamped to 0, so 0 · exp never becomes 0 · inf = NaN.
  const auto x = hn::Min(hn::Sub(hn::LoadU(d, log_lik), offset), hn::Zero(d));
  const auto min_arg = hn::Set(d, kMinExpArg);
  // The clamp keeps the exponential's reconstruction out of the subnormal range,
  // and the select turns those factors into exact zeros.
  const auto factor =
      hn::IfThenZeroElse(hn::Lt(x, min_arg), ExpNonPositive(d, hn::Max(x, min_arg)));
  const auto product = hn::Mul(hn::Mul(hn::LoadU(d, bel), scale), factor);
  const auto kept = hn::IfThenZeroElse(hn::Lt(product, hn::Set(d, kFlushToZero)), product);
  hn::StoreU(kept, d, bel);
  return kept;
}

void MultiplyByExp(float* HWY_RESTRICT bel, const float* HWY_RESTRICT log_lik, std::size_t n,
                   float offset, float scale) {
  const hn::ScalableTag<float> d;
  const std::size_t N = hn::Lanes(d);
  const auto off = hn::Set(d, offset);
  const auto s = hn::Set(d, scale);
  std::size_t i = 0;
  // Exp is a ~15-op dependency chain per vector; independent iterations overlap
  // in the out-of-order window, so the loop stays throughput-bound.
  for (; i + N <= n; i += N) MultiplyByExpStep(d, bel + i, log_lik + i, off, s);
  const hn::CappedTag<float, 1> d1;
  const auto off1 = hn::Set(d1, offset);
  const auto s1 = hn::Set(d1, scale);
  for (; i < n; ++i) MultiplyByExpStep(d1, bel + i, log_lik + i, off1, s1);
}

// ---------------------------------------------------------------------------

const char* TargetNameOfThisCode() { return hwy::TargetName(HWY_TARGET); }

}  // namespace amloc::kernels::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace amloc::kernels {

HWY_EXPORT(AddShiftedScaled);
HWY_EXPORT(WeightedSum);
HWY_EXPORT(SlidingWeightedSum);
HWY_EXPORT(ShiftedWeightedSum);
HWY_EXPORT(ApplyMask);
HWY_EXPORT(Sum);
HWY_EXPORT(MaskAndSum);
HWY_EXPORT(Scale);
HWY_EXPORT(EntropySum);
HWY_EXPORT(MultiplyByExp);
HWY_EXPORT(TargetNameOfThisCode);

void AddShiftedScaled(const float* src, float* dst, std::size_t n, std::ptrdiff_t shift,
                      float weight) {
  HWY_DYNAMIC_DISPATCH(AddShiftedScaled)(src, dst, n, shift, weight);
}

void WeightedSum(const float* const* sources, const float* weights, std::size_t count,
                 std::size_t n, float* dst) {
  HWY_DYNAMIC_DISPATCH(WeightedSum)(sources, weights, count, n, dst);
}

void SlidingWeightedSum(const float* const* sources, const float* weights, std::size_t taps,
                        std::size_t outputs, std::size_t n, float* const* dsts) {
  HWY_DYNAMIC_DISPATCH(SlidingWeightedSum)(sources, weights, taps, outputs, n, dsts);
}

void ShiftedWeightedSum(const float* src, std::size_t n_src, const std::ptrdiff_t* shifts,
                        const float* weights, std::size_t count, std::size_t n, float* dst) {
  HWY_DYNAMIC_DISPATCH(ShiftedWeightedSum)(src, n_src, shifts, weights, count, n, dst);
}

void ApplyMask(float* row, const std::uint8_t* mask, std::size_t n) {
  HWY_DYNAMIC_DISPATCH(ApplyMask)(row, mask, n);
}

double MaskAndSum(float* row, const std::uint8_t* mask, std::size_t n) {
  return HWY_DYNAMIC_DISPATCH(MaskAndSum)(row, mask, n);
}

double Sum(const float* row, std::size_t n) { return HWY_DYNAMIC_DISPATCH(Sum)(row, n); }

void Scale(float* row, std::size_t n, float factor) { HWY_DYNAMIC_DISPATCH(Scale)(row, n, factor); }

double EntropySum(const float* p, std::size_t n) { return HWY_DYNAMIC_DISPATCH(EntropySum)(p, n); }

void MultiplyByExp(float* bel, const float* log_lik, std::size_t n, float offset, float scale) {
  HWY_DYNAMIC_DISPATCH(MultiplyByExp)(bel, log_lik, n, offset, scale);
}

const char* ActiveTargetName() { return HWY_DYNAMIC_DISPATCH(TargetNameOfThisCode)(); }

}  // namespace amloc::kernels
#endif  // HWY_ONCE
