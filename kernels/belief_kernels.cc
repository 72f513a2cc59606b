// Highway implementations of the row kernels declared in belief_kernels.h.
//
// foreach_target.h re-includes this file once per SIMD target compiled into the
// binary (AVX3, AVX2, SSE4, SSSE3 and EMU128 on x86-64 with the default policy);
// HWY_DYNAMIC_DISPATCH in the wrappers at the bottom picks the best one the CPU
// supports at run time.
//
// Loop shape: a vector loop over whole vectors, then a remainder of fewer than one
// vector. Elementwise kernels whose result is exact per element (AddLookup, Scale,
// ApplyMask, MaxWherePositive, Sum's promotion) finish with plain scalar code,
// which gives the same bits as the vector lanes. Kernels whose vector math differs
// from scalar math (Exp, Log, fused multiply-add) finish with one-lane vectors of
// the same target, so every element of a row gets the same arithmetic. No masked
// tails: in Highway 1.0.3 MaskedLoad on SSE4 reads a whole vector, past the row.

#include "kernels/belief_kernels.h"

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <limits>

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

void WeightedSum(const float* const* HWY_RESTRICT sources, const float* HWY_RESTRICT weights,
                 std::size_t count, std::size_t n, float* HWY_RESTRICT dst) {
  const hn::ScalableTag<float> d;
  const std::size_t N = hn::Lanes(d);
  std::size_t i = 0;
  // The sum stays in a register across all sources: each source is read once and
  // dst written once, instead of `count` read-modify-write passes over dst.
  for (; i + N <= n; i += N) WeightedSumStep(d, sources, weights, count, i, dst);
  const hn::CappedTag<float, 1> d1;
  for (; i < n; ++i) WeightedSumStep(d1, sources, weights, count, i, dst);
}

// ---------------------------------------------------------------------------
// ApplyMask

void ApplyMask(float* HWY_RESTRICT row, const std::uint8_t* HWY_RESTRICT mask, std::size_t n) {
  const hn::ScalableTag<float> df;
  const hn::RebindToSigned<decltype(df)> di;
  const hn::Rebind<std::uint8_t, decltype(di)> d8;  // one byte per float lane
  const std::size_t N = hn::Lanes(df);
  std::size_t i = 0;
  for (; i + N <= n; i += N) {
    const auto m = hn::PromoteTo(di, hn::LoadU(d8, mask + i));
    const auto is_zero = hn::RebindMask(df, hn::Eq(m, hn::Zero(di)));
    hn::StoreU(hn::IfThenZeroElse(is_zero, hn::LoadU(df, row + i)), df, row + i);
  }
  for (; i < n; ++i) {
    if (mask[i] == 0) row[i] = 0.0f;
  }
}

// ---------------------------------------------------------------------------
// Sum

double Sum(const float* HWY_RESTRICT row, std::size_t n) {
  const hn::ScalableTag<double> dd;
  const hn::Rebind<float, decltype(dd)> df;  // half-width float vector, one per double lane
  const std::size_t N = hn::Lanes(dd);
  // Four independent accumulators: a double add has 3-4 cycles of latency and two
  // ports issue one each per cycle, so a single chain would run at 1/8 of peak.
  auto acc0 = hn::Zero(dd);
  auto acc1 = hn::Zero(dd);
  auto acc2 = hn::Zero(dd);
  auto acc3 = hn::Zero(dd);
  std::size_t i = 0;
  for (; i + 4 * N <= n; i += 4 * N) {
    acc0 = hn::Add(acc0, hn::PromoteTo(dd, hn::LoadU(df, row + i)));
    acc1 = hn::Add(acc1, hn::PromoteTo(dd, hn::LoadU(df, row + i + N)));
    acc2 = hn::Add(acc2, hn::PromoteTo(dd, hn::LoadU(df, row + i + 2 * N)));
    acc3 = hn::Add(acc3, hn::PromoteTo(dd, hn::LoadU(df, row + i + 3 * N)));
  }
  for (; i + N <= n; i += N) acc0 = hn::Add(acc0, hn::PromoteTo(dd, hn::LoadU(df, row + i)));
  // Fixed combination order: the result depends only on n and the values.
  const auto acc = hn::Add(hn::Add(acc0, acc1), hn::Add(acc2, acc3));
  HWY_ALIGN double lanes[hn::MaxLanes(dd)];
  hn::Store(acc, dd, lanes);
  double total = 0.0;
  for (std::size_t k = 0; k < N; ++k) total += lanes[k];
  for (; i < n; ++i) total += static_cast<double>(row[i]);
  return total;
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

// p·ln p per lane, 0 where p <= 0 (log is evaluated on 1 there).
template <class D>
HWY_INLINE hn::Vec<D> PLogP(D d, hn::Vec<D> p) {
  const auto positive = hn::Gt(p, hn::Zero(d));
  const auto safe = hn::IfThenElse(positive, p, hn::Set(d, 1.0));
  return hn::Mul(safe, hn::Log(d, safe));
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
// AddLookup
//
// Two strategies. Gathers are general but slow on many cores (on AMD Zen 4 a
// 16-lane gather costs about as much as 16 scalar loads). When the largest bin of
// the row is small, as for range bins (|D| around 64-128), the table instead sits
// in registers and each lane picks its entry with in-register permutes, one per
// table unit, blended by index range. A unit is one vector (TableLookupLanes), or
// on AVX-512 two vectors, 32 entries (vpermt2ps).

#if HWY_ARCH_X86 && HWY_TARGET <= HWY_AVX3
constexpr std::size_t kVectorsPerUnit = 2;
#else
constexpr std::size_t kVectorsPerUnit = 1;
#endif
// Table units held in registers: up to 128 entries on AVX-512 (4 × 32) and 32 on
// AVX2 (4 × 8; more units spill the 16 ymm registers and lose to the gather).
// Targets without AVX2 have no fast permute and gather in scalar code anyway, so
// they always take the gather path. Measured on AMD Zen 4, rows of 1120: 4.6× the
// scalar reference with 64 entries, 3.0× with 128; the gather path runs at 0.9×.
#if HWY_ARCH_X86 && HWY_TARGET > HWY_AVX2
constexpr std::size_t kMaxUnits = 0;
#else
constexpr std::size_t kMaxUnits = 4;
#endif

// Returns the largest of bins[0, n), n >= Lanes(float).
template <typename Bin>
HWY_INLINE std::size_t MaxBin(const Bin* HWY_RESTRICT bins, std::size_t n) {
  const hn::ScalableTag<float> df;
  const hn::RebindToSigned<decltype(df)> di;
  const hn::Rebind<Bin, decltype(di)> db;
  const std::size_t N = hn::Lanes(df);
  auto vmax = hn::Zero(di);
  std::size_t i = 0;
  for (; i + N <= n; i += N) vmax = hn::Max(vmax, hn::PromoteTo(di, hn::LoadU(db, bins + i)));
  // The last, overlapping vector covers the remainder.
  vmax = hn::Max(vmax, hn::PromoteTo(di, hn::LoadU(db, bins + n - N)));
  return static_cast<std::size_t>(hn::GetLane(hn::MaxOfLanes(di, vmax)));
}

// acc[i] += table[bins[i]] by gathers; any table size.
template <typename Bin>
HWY_INLINE void AddLookupGather(const Bin* HWY_RESTRICT bins, const float* HWY_RESTRICT table,
                                std::size_t n, float* HWY_RESTRICT acc) {
  const hn::ScalableTag<float> df;
  const hn::RebindToSigned<decltype(df)> di;
  const hn::Rebind<Bin, decltype(di)> db;  // one bin per float lane
  const std::size_t N = hn::Lanes(df);
  std::size_t i = 0;
  // Iterations are independent, so several gathers are in flight at once.
  for (; i + N <= n; i += N) {
    const auto idx = hn::PromoteTo(di, hn::LoadU(db, bins + i));
    hn::StoreU(hn::Add(hn::LoadU(df, acc + i), hn::GatherIndex(df, table, idx)), df, acc + i);
  }
  for (; i < n; ++i) acc[i] += table[bins[i]];
}

// Entry idx mod (entries per unit) of table unit `u` (vectors t[2u], t[2u+1] on
// AVX-512, t[u] elsewhere); `lane` is the index vector ready for the permute.
template <class DF, class VI, class Lane>
HWY_INLINE hn::Vec<DF> LookupInUnit(DF df, const hn::Vec<DF>* t, std::size_t u, VI idx, Lane lane) {
#if HWY_ARCH_X86 && HWY_TARGET <= HWY_AVX3
  (void)df;
  (void)lane;
  // vpermt2ps uses the low 5 index bits: bit 4 picks t[2u + 1].
  return hn::Vec<DF>{_mm512_permutex2var_ps(t[2 * u].raw, idx.raw, t[2 * u + 1].raw)};
#else
  (void)df;
  (void)idx;
  return hn::TableLookupLanes(t[u], lane);
#endif
}

// acc[i] += table[bins[i]] with the table in kUnits register units; every bin is
// below `entries`, which is more than (kUnits − 1) units' worth.
template <std::size_t kUnits, typename Bin>
HWY_INLINE void AddLookupPermute(const Bin* HWY_RESTRICT bins, const float* HWY_RESTRICT table,
                                 std::size_t entries, std::size_t n, float* HWY_RESTRICT acc) {
  const hn::ScalableTag<float> df;
  const hn::RebindToSigned<decltype(df)> di;
  const hn::Rebind<Bin, decltype(di)> db;
  const std::size_t N = hn::Lanes(df);
  constexpr std::size_t kVectors = kUnits * kVectorsPerUnit;
  // Load the table without reading past entry `entries` − 1: whole vectors
  // directly, the partial last one through a zero-padded copy.
  hn::Vec<decltype(df)> t[kVectors];
  for (std::size_t k = 0; k < kVectors; ++k) {
    if ((k + 1) * N <= entries) {
      t[k] = hn::LoadU(df, table + k * N);
    } else {
      HWY_ALIGN float part[hn::MaxLanes(df)] = {};
      if (k * N < entries) std::memcpy(part, table + k * N, (entries - k * N) * sizeof(float));
      t[k] = hn::Load(df, part);
    }
  }
  const std::size_t unit_entries = kVectorsPerUnit * N;
  const auto low_bits = hn::Set(di, static_cast<std::int32_t>(N - 1));
  std::size_t i = 0;
  for (; i + N <= n; i += N) {
    const auto idx = hn::PromoteTo(di, hn::LoadU(db, bins + i));
    const auto lane = hn::IndicesFromVec(df, hn::And(idx, low_bits));
    auto value = LookupInUnit(df, t, 0, idx, lane);
    // Unit u serves the lanes with idx >= u·unit_entries; later units overwrite.
    for (std::size_t u = 1; u < kUnits; ++u) {
      const auto last_before_u = hn::Set(di, static_cast<std::int32_t>(u * unit_entries - 1));
      const auto in_u = hn::RebindMask(df, hn::Gt(idx, last_before_u));
      value = hn::IfThenElse(in_u, LookupInUnit(df, t, u, idx, lane), value);
    }
    hn::StoreU(hn::Add(hn::LoadU(df, acc + i), value), df, acc + i);
  }
  for (; i < n; ++i) acc[i] += table[bins[i]];
}

template <typename Bin>
HWY_INLINE void AddLookupT(const Bin* HWY_RESTRICT bins, const float* HWY_RESTRICT table,
                           std::size_t n, float* HWY_RESTRICT acc) {
#if HWY_TARGET != HWY_SCALAR
  const hn::ScalableTag<float> df;
  const std::size_t N = hn::Lanes(df);
  if (kMaxUnits > 0 && n >= N) {
    // Every bin indexes into `table`, so entries [0, max bin] may be read.
    const std::size_t entries = MaxBin(bins, n) + 1;
    const std::size_t unit_entries = kVectorsPerUnit * N;
    const std::size_t units = (entries + unit_entries - 1) / unit_entries;
    if (units <= kMaxUnits) {
      switch (units) {
        case 1:
          return AddLookupPermute<1>(bins, table, entries, n, acc);
        case 2:
          return AddLookupPermute<2>(bins, table, entries, n, acc);
        case 3:
          return AddLookupPermute<3>(bins, table, entries, n, acc);
        default:
          return AddLookupPermute<4>(bins, table, entries, n, acc);
      }
    }
  }
#endif
  AddLookupGather(bins, table, n, acc);
}

void AddLookup8(const std::uint8_t* HWY_RESTRICT bins, const float* HWY_RESTRICT table,
                std::size_t n, float* HWY_RESTRICT acc) {
  AddLookupT(bins, table, n, acc);
}

void AddLookup16(const std::uint16_t* HWY_RESTRICT bins, const float* HWY_RESTRICT table,
                 std::size_t n, float* HWY_RESTRICT acc) {
  AddLookupT(bins, table, n, acc);
}

// ---------------------------------------------------------------------------
// MaxWherePositive

float MaxWherePositive(const float* HWY_RESTRICT values, const float* HWY_RESTRICT weights,
                       std::size_t n) {
  const hn::ScalableTag<float> d;
  const std::size_t N = hn::Lanes(d);
  const float kNegInf = -std::numeric_limits<float>::infinity();
  const auto neg_inf = hn::Set(d, kNegInf);
  const auto zero = hn::Zero(d);
  // Two accumulators hide the latency of the max (the loop is load-bound).
  auto max0 = neg_inf;
  auto max1 = neg_inf;
  std::size_t i = 0;
  for (; i + 2 * N <= n; i += 2 * N) {
    const auto v0 = hn::LoadU(d, values + i);
    const auto v1 = hn::LoadU(d, values + i + N);
    max0 = hn::Max(max0, hn::IfThenElse(hn::Gt(hn::LoadU(d, weights + i), zero), v0, neg_inf));
    max1 = hn::Max(max1, hn::IfThenElse(hn::Gt(hn::LoadU(d, weights + i + N), zero), v1, neg_inf));
  }
  for (; i + N <= n; i += N) {
    const auto v = hn::LoadU(d, values + i);
    max0 = hn::Max(max0, hn::IfThenElse(hn::Gt(hn::LoadU(d, weights + i), zero), v, neg_inf));
  }
  // The lanes are reduced by hand: Highway 1.0.3's MaxOfLanes on EMU128 starts
  // from the lowest finite float, so all −inf lanes would give −FLT_MAX.
  float lanes[HWY_MAX_BYTES / sizeof(float)];
  hn::StoreU(hn::Max(max0, max1), d, lanes);
  float result = kNegInf;
  for (std::size_t j = 0; j < N; ++j) result = lanes[j] > result ? lanes[j] : result;
  for (; i < n; ++i) {
    if (weights[i] > 0.0f && values[i] > result) result = values[i];
  }
  return result;
}

// ---------------------------------------------------------------------------
// MultiplyByExp

template <class D>
HWY_INLINE void MultiplyByExpStep(D d, float* HWY_RESTRICT bel, const float* HWY_RESTRICT log_lik,
                                  hn::Vec<D> offset) {
  const auto x = hn::Sub(hn::LoadU(d, log_lik), offset);
  const auto min_arg = hn::Set(d, kMinExpArg);
  // Exp is valid for any x <= 104; the clamp keeps its reconstruction out of the
  // subnormal range, and the select turns those factors into exact zeros.
  const auto factor = hn::IfThenZeroElse(hn::Lt(x, min_arg), hn::Exp(d, hn::Max(x, min_arg)));
  const auto product = hn::Mul(hn::LoadU(d, bel), factor);
  hn::StoreU(hn::IfThenZeroElse(hn::Lt(product, hn::Set(d, kFlushToZero)), product), d, bel);
}

void MultiplyByExp(float* HWY_RESTRICT bel, const float* HWY_RESTRICT log_lik, std::size_t n,
                   float offset) {
  const hn::ScalableTag<float> d;
  const std::size_t N = hn::Lanes(d);
  const auto off = hn::Set(d, offset);
  std::size_t i = 0;
  // Exp is a ~15-op dependency chain per vector; independent iterations overlap
  // in the out-of-order window, so the loop stays throughput-bound.
  for (; i + N <= n; i += N) MultiplyByExpStep(d, bel + i, log_lik + i, off);
  const hn::CappedTag<float, 1> d1;
  const auto off1 = hn::Set(d1, offset);
  for (; i < n; ++i) MultiplyByExpStep(d1, bel + i, log_lik + i, off1);
}

// ---------------------------------------------------------------------------

const char* TargetNameOfThisCode() { return hwy::TargetName(HWY_TARGET); }

}  // namespace amloc::kernels::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace amloc::kernels {

HWY_EXPORT(AddShiftedScaled);
HWY_EXPORT(WeightedSum);
HWY_EXPORT(ApplyMask);
HWY_EXPORT(Sum);
HWY_EXPORT(Scale);
HWY_EXPORT(EntropySum);
HWY_EXPORT(AddLookup8);
HWY_EXPORT(AddLookup16);
HWY_EXPORT(MaxWherePositive);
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

void ApplyMask(float* row, const std::uint8_t* mask, std::size_t n) {
  HWY_DYNAMIC_DISPATCH(ApplyMask)(row, mask, n);
}

double Sum(const float* row, std::size_t n) { return HWY_DYNAMIC_DISPATCH(Sum)(row, n); }

void Scale(float* row, std::size_t n, float factor) { HWY_DYNAMIC_DISPATCH(Scale)(row, n, factor); }

double EntropySum(const float* p, std::size_t n) { return HWY_DYNAMIC_DISPATCH(EntropySum)(p, n); }

void AddLookup(const std::uint8_t* bins, const float* table, std::size_t n, float* acc) {
  HWY_DYNAMIC_DISPATCH(AddLookup8)(bins, table, n, acc);
}

void AddLookup(const std::uint16_t* bins, const float* table, std::size_t n, float* acc) {
  HWY_DYNAMIC_DISPATCH(AddLookup16)(bins, table, n, acc);
}

float MaxWherePositive(const float* values, const float* weights, std::size_t n) {
  return HWY_DYNAMIC_DISPATCH(MaxWherePositive)(values, weights, n);
}

void MultiplyByExp(float* bel, const float* log_lik, std::size_t n, float offset) {
  HWY_DYNAMIC_DISPATCH(MultiplyByExp)(bel, log_lik, n, offset);
}

const char* ActiveTargetName() { return HWY_DYNAMIC_DISPATCH(TargetNameOfThisCode)(); }

}  // namespace amloc::kernels
#endif  // HWY_ONCE
