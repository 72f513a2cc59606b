// Highway implementations of the sensor update's lookups declared in
// belief_kernels.h: AddLookup, SumLookups (every beam of a scan added in one pass
// over a block of cells held in registers) and MaxWherePositive. Re-included once
// per SIMD target by foreach_target.h, as belief_kernels.cc is; the same loop
// shape (whole vectors, then a scalar remainder that gives the same bits).

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <limits>

#include "kernels/belief_kernels.h"

// clang-format off
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "kernels/lookup_kernels.cc"
#include "hwy/foreach_target.h"  // IWYU pragma: keep
#include "hwy/highway.h"
// clang-format on

HWY_BEFORE_NAMESPACE();
namespace amloc::kernels::HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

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

// Loads a table of `entries` floats into kUnits register units without reading
// past its end: whole vectors directly, the partial last one through a zero-padded
// copy.
template <std::size_t kUnits, class DF>
HWY_INLINE void LoadTableUnits(DF df, const float* HWY_RESTRICT table, std::size_t entries,
                               hn::Vec<DF>* t) {
  const std::size_t N = hn::Lanes(df);
  for (std::size_t k = 0; k < kUnits * kVectorsPerUnit; ++k) {
    if ((k + 1) * N <= entries) {
      t[k] = hn::LoadU(df, table + k * N);
    } else {
      HWY_ALIGN float part[hn::MaxLanes(df)] = {};
      if (k * N < entries) std::memcpy(part, table + k * N, (entries - k * N) * sizeof(float));
      t[k] = hn::Load(df, part);
    }
  }
}

// Returns table[bins[j]] for the Lanes(df) bins at `bins`, the table in kUnits
// register units `t` (every bin below kUnits units' worth of entries).
template <std::size_t kUnits, class DF, typename Bin>
HWY_INLINE hn::Vec<DF> LookupVector(DF df, const hn::Vec<DF>* t, const Bin* HWY_RESTRICT bins) {
  const hn::RebindToSigned<DF> di;
  const hn::Rebind<Bin, decltype(di)> db;
  const std::size_t N = hn::Lanes(df);
  const std::size_t unit_entries = kVectorsPerUnit * N;
  const auto idx = hn::PromoteTo(di, hn::LoadU(db, bins));
  const auto lane =
      hn::IndicesFromVec(df, hn::And(idx, hn::Set(di, static_cast<std::int32_t>(N - 1))));
  auto value = LookupInUnit(df, t, 0, idx, lane);
  // Unit u serves the lanes with idx >= u·unit_entries; later units overwrite.
  for (std::size_t u = 1; u < kUnits; ++u) {
    const auto last_before_u = hn::Set(di, static_cast<std::int32_t>(u * unit_entries - 1));
    const auto in_u = hn::RebindMask(df, hn::Gt(idx, last_before_u));
    value = hn::IfThenElse(in_u, LookupInUnit(df, t, u, idx, lane), value);
  }
  return value;
}

// acc[i] += table[bins[i]] with the table in kUnits register units; every bin is
// below `entries`, which is more than (kUnits − 1) units' worth.
template <std::size_t kUnits, typename Bin>
HWY_INLINE void AddLookupPermute(const Bin* HWY_RESTRICT bins, const float* HWY_RESTRICT table,
                                 std::size_t entries, std::size_t n, float* HWY_RESTRICT acc) {
  const hn::ScalableTag<float> df;
  const std::size_t N = hn::Lanes(df);
  hn::Vec<decltype(df)> t[kUnits * kVectorsPerUnit];
  LoadTableUnits<kUnits>(df, table, entries, t);
  std::size_t i = 0;
  for (; i + N <= n; i += N) {
    const auto value = LookupVector<kUnits>(df, t, bins + i);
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
// SumLookups
//
// All tables of a scan in one pass: a block of the sums stays in registers while
// every table adds in, so each sum is loaded and stored once per group of tables
// instead of once per table, and the maximum is taken on the way out. Tables go
// through a small aligned copy (zero-padded to whole units), so the loads of a
// table's units per block come from L1 and never read past `entries`.

// Tables handled per pass over the sums (a whole 24-sonar scan): their units fit a
// stack copy of at most 16 KiB.
constexpr std::size_t kTableGroup = 32;
// Vectors of sums held in registers per block. AVX-512: 8 sums + 4 table units +
// index, two lookups and a mask stay within the 32 zmm registers; elsewhere 4 of
// the 16 registers.
#if HWY_ARCH_X86 && HWY_TARGET <= HWY_AVX3
constexpr std::size_t kSumBlock = 8;
#else
constexpr std::size_t kSumBlock = 4;
#endif

// Combines the lanes of `vmax` with `result` by hand (see MaxWherePositive).
template <class D>
HWY_INLINE float MaxOfLanesAnd(D d, hn::Vec<D> vmax, float result) {
  float lanes[HWY_MAX_BYTES / sizeof(float)];
  hn::StoreU(vmax, d, lanes);
  for (std::size_t j = 0; j < hn::Lanes(d); ++j) result = lanes[j] > result ? lanes[j] : result;
  return result;
}

// Returns max(vmax, v where w > 0, else −inf) lane by lane.
template <class D>
HWY_INLINE hn::Vec<D> MaxWhere(D d, hn::Vec<D> vmax, hn::Vec<D> v, hn::Vec<D> w) {
  const auto neg_inf = hn::Set(d, -std::numeric_limits<float>::infinity());
  return hn::Max(vmax, hn::IfThenElse(hn::Gt(w, hn::Zero(d)), v, neg_inf));
}

// Scalar sums for elements [i, n) of tables [first, first + group); the maximum
// where weights > 0 is folded into `result` when `last`.
template <typename Bin>
HWY_INLINE void SumLookupsTail(const Bin* const* HWY_RESTRICT bins,
                               const float* const* HWY_RESTRICT tables, std::size_t first,
                               std::size_t group, std::size_t i, std::size_t n,
                               const float* HWY_RESTRICT weights, float* HWY_RESTRICT sums,
                               bool last, float& result) {
  for (; i < n; ++i) {
    float s = first == 0 ? 0.0f : sums[i];
    for (std::size_t k = first; k < first + group; ++k) s += tables[k][bins[k][i]];
    sums[i] = s;
    if (last && weights[i] > 0.0f && s > result) result = s;
  }
}

// Copies tables [0, group) of `tables` into `units` as kUnits register units each
// (zero-padded past `entries`), so a block's loads of them come from L1.
template <std::size_t kUnits, class DF>
HWY_INLINE void StageTableUnits(DF df, const float* const* HWY_RESTRICT tables, std::size_t group,
                                std::size_t entries, float* HWY_RESTRICT units) {
  constexpr std::size_t kVectors = kUnits * kVectorsPerUnit;
  const std::size_t N = hn::Lanes(df);
  for (std::size_t k = 0; k < group; ++k) {
    hn::Vec<DF> t[kVectors];
    LoadTableUnits<kUnits>(df, tables[k], entries, t);
    for (std::size_t v = 0; v < kVectors; ++v) hn::Store(t[v], df, units + (k * kVectors + v) * N);
  }
}

// Adds tables [first, first + group), staged in `units`, to the sums of cells
// [i, n): single vectors, then scalar elements. With `last`, folds the lanes of
// `vmax` and the maximum where weights > 0 into `result`.
template <std::size_t kUnits, class DF, typename Bin>
HWY_INLINE void SumLookupsRest(DF df, const float* HWY_RESTRICT units,
                               const Bin* const* HWY_RESTRICT bins,
                               const float* const* HWY_RESTRICT tables, std::size_t first,
                               std::size_t group, std::size_t i, std::size_t n,
                               const float* HWY_RESTRICT weights, float* HWY_RESTRICT sums,
                               bool last, hn::Vec<DF> vmax, float& result) {
  using V = hn::Vec<DF>;
  constexpr std::size_t kVectors = kUnits * kVectorsPerUnit;
  const std::size_t N = hn::Lanes(df);
  for (; i + N <= n; i += N) {
    V acc = first == 0 ? hn::Zero(df) : hn::LoadU(df, sums + i);
    for (std::size_t k = 0; k < group; ++k) {
      V t[kVectors];
      for (std::size_t v = 0; v < kVectors; ++v)
        t[v] = hn::Load(df, units + (k * kVectors + v) * N);
      acc = hn::Add(acc, LookupVector<kUnits>(df, t, bins[first + k] + i));
    }
    hn::StoreU(acc, df, sums + i);
    if (last) vmax = MaxWhere(df, vmax, acc, hn::LoadU(df, weights + i));
  }
  if (last) result = MaxOfLanesAnd(df, vmax, result);
  SumLookupsTail(bins, tables, first, group, i, n, weights, sums, last, result);
}

// SumLookups by gathers; any table size.
template <typename Bin>
HWY_INLINE float SumLookupsGather(const Bin* const* HWY_RESTRICT bins,
                                  const float* const* HWY_RESTRICT tables, std::size_t count,
                                  std::size_t n, const float* HWY_RESTRICT weights,
                                  float* HWY_RESTRICT sums) {
  const hn::ScalableTag<float> df;
  const hn::RebindToSigned<decltype(df)> di;
  const hn::Rebind<Bin, decltype(di)> db;
  const std::size_t N = hn::Lanes(df);
  auto vmax = hn::Set(df, -std::numeric_limits<float>::infinity());
  std::size_t i = 0;
  for (; i + N <= n; i += N) {
    auto acc = hn::Zero(df);
    for (std::size_t k = 0; k < count; ++k) {
      const auto idx = hn::PromoteTo(di, hn::LoadU(db, bins[k] + i));
      acc = hn::Add(acc, hn::GatherIndex(df, tables[k], idx));
    }
    hn::StoreU(acc, df, sums + i);
    vmax = MaxWhere(df, vmax, acc, hn::LoadU(df, weights + i));
  }
  float result = MaxOfLanesAnd(df, vmax, -std::numeric_limits<float>::infinity());
  SumLookupsTail(bins, tables, 0, count, i, n, weights, sums, true, result);
  return result;
}

// SumLookups of elements [begin, n) (the maximum over those) with each table in
// kUnits register units, kSumBlock vectors of sums in registers per block; every
// bin is below `entries`.
template <std::size_t kUnits, typename Bin>
HWY_INLINE float SumLookupsPermute(const Bin* const* HWY_RESTRICT bins,
                                   const float* const* HWY_RESTRICT tables, std::size_t count,
                                   std::size_t entries, std::size_t begin, std::size_t n,
                                   const float* HWY_RESTRICT weights, float* HWY_RESTRICT sums) {
  using DF = hn::ScalableTag<float>;
  const DF df;
  using V = hn::Vec<DF>;
  const std::size_t N = hn::Lanes(df);
  constexpr std::size_t kVectors = kUnits * kVectorsPerUnit;  // per table
  HWY_ALIGN float units[kTableGroup * kVectors * hn::MaxLanes(df)];
  float result = -std::numeric_limits<float>::infinity();
  std::size_t first = 0;
  do {
    const std::size_t group = count - first < kTableGroup ? count - first : kTableGroup;
    const bool last = first + group == count;
    StageTableUnits<kUnits>(df, tables + first, group, entries, units);
    auto vmax = hn::Set(df, -std::numeric_limits<float>::infinity());
    std::size_t i = begin;
    // Whole blocks: the sums stay in registers across the group's tables.
    for (; i + kSumBlock * N <= n; i += kSumBlock * N) {
      V acc[kSumBlock];
      for (std::size_t b = 0; b < kSumBlock; ++b) {
        acc[b] = first == 0 ? hn::Zero(df) : hn::LoadU(df, sums + i + b * N);
      }
      for (std::size_t k = 0; k < group; ++k) {
        V t[kVectors];
        for (std::size_t v = 0; v < kVectors; ++v) {
          t[v] = hn::Load(df, units + (k * kVectors + v) * N);
        }
        const Bin* HWY_RESTRICT b_k = bins[first + k] + i;
        for (std::size_t b = 0; b < kSumBlock; ++b) {
          acc[b] = hn::Add(acc[b], LookupVector<kUnits>(df, t, b_k + b * N));
        }
      }
      for (std::size_t b = 0; b < kSumBlock; ++b) {
        hn::StoreU(acc[b], df, sums + i + b * N);
        if (last) vmax = MaxWhere(df, vmax, acc[b], hn::LoadU(df, weights + i + b * N));
      }
    }
    SumLookupsRest<kUnits>(df, units, bins, tables, first, group, i, n, weights, sums, last, vmax,
                           result);
    first += group;
  } while (first < count);
  return result;
}

#if HWY_ARCH_X86 && HWY_TARGET <= HWY_AVX3
#include "kernels/sum_lookups_avx3-inl.h"  // inside the per-target namespace
#endif                                     // AVX-512

template <typename Bin>
HWY_INLINE float SumLookupsT(const Bin* const* HWY_RESTRICT bins,
                             const float* const* HWY_RESTRICT tables, std::size_t count,
                             std::size_t entries, std::size_t n, const float* HWY_RESTRICT weights,
                             float* HWY_RESTRICT sums) {
#if HWY_TARGET != HWY_SCALAR
  const hn::ScalableTag<float> df;
  const std::size_t unit_entries = kVectorsPerUnit * hn::Lanes(df);
  const std::size_t units = (entries + unit_entries - 1) / unit_entries;
  if (kMaxUnits > 0 && units <= kMaxUnits) {
    switch (units) {
      case 0:
      case 1:
        return SumLookupsPermute<1>(bins, tables, count, entries, 0, n, weights, sums);
      case 2:
        return SumLookupsPermute<2>(bins, tables, count, entries, 0, n, weights, sums);
      case 3:
        return SumLookupsPermute<3>(bins, tables, count, entries, 0, n, weights, sums);
      default:
        return SumLookupsPermute<4>(bins, tables, count, entries, 0, n, weights, sums);
    }
  }
#else
  (void)entries;
#endif
  return SumLookupsGather(bins, tables, count, n, weights, sums);
}

float SumLookups8(const std::uint8_t* const* HWY_RESTRICT bins,
                  const float* const* HWY_RESTRICT tables, std::size_t count, std::size_t entries,
                  std::size_t n, const float* HWY_RESTRICT weights, float* HWY_RESTRICT sums) {
#if HWY_ARCH_X86 && HWY_TARGET <= HWY_AVX3
  switch ((entries + 31) / 32) {
    case 0:
    case 1:
    case 2:
      return SumLookupsWords(bins, tables, count, entries, n, weights, sums);
    case 3:
      return SumLookupsPacked<3>(bins, tables, count, entries, n, weights, sums);
    case 4:
      return SumLookupsPacked<4>(bins, tables, count, entries, n, weights, sums);
    default:
      break;
  }
#endif
  return SumLookupsT(bins, tables, count, entries, n, weights, sums);
}

float SumLookups16(const std::uint16_t* const* HWY_RESTRICT bins,
                   const float* const* HWY_RESTRICT tables, std::size_t count, std::size_t entries,
                   std::size_t n, const float* HWY_RESTRICT weights, float* HWY_RESTRICT sums) {
  return SumLookupsT(bins, tables, count, entries, n, weights, sums);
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

}  // namespace amloc::kernels::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace amloc::kernels {

HWY_EXPORT(AddLookup8);
HWY_EXPORT(AddLookup16);
HWY_EXPORT(MaxWherePositive);
HWY_EXPORT(SumLookups8);
HWY_EXPORT(SumLookups16);

void AddLookup(const std::uint8_t* bins, const float* table, std::size_t n, float* acc) {
  HWY_DYNAMIC_DISPATCH(AddLookup8)(bins, table, n, acc);
}

void AddLookup(const std::uint16_t* bins, const float* table, std::size_t n, float* acc) {
  HWY_DYNAMIC_DISPATCH(AddLookup16)(bins, table, n, acc);
}

float MaxWherePositive(const float* values, const float* weights, std::size_t n) {
  return HWY_DYNAMIC_DISPATCH(MaxWherePositive)(values, weights, n);
}

float SumLookups(const std::uint8_t* const* bins, const float* const* tables, std::size_t count,
                 std::size_t entries, std::size_t n, const float* weights, float* sums) {
  return HWY_DYNAMIC_DISPATCH(SumLookups8)(bins, tables, count, entries, n, weights, sums);
}

float SumLookups(const std::uint16_t* const* bins, const float* const* tables, std::size_t count,
                 std::size_t entries, std::size_t n, const float* weights, float* sums) {
  return HWY_DYNAMIC_DISPATCH(SumLookups16)(bins, tables, count, entries, n, weights, sums);
}

}  // namespace amloc::kernels
#endif  // HWY_ONCE
