// The AVX-512 paths of SumLookups (lookup_kernels.cc): the bins of 64 cells per
// load, tables looked up with permutes. No include guard: lookup_kernels.cc
// includes this inside its per-target namespace, once for each target that
// foreach_target.h compiles, and only where the target is AVX-512.
// NOLINT(build/header_guard)

// AVX-512 with 8-bit bins: one 64-byte load per table serves 64 cells. Lane j of
// that load, read as int32, holds the bins of cells 4j … 4j + 3, and vpermt2ps
// reads only its index's low 5 bits, so shifting right by 8c turns it into the
// index vector of cells 4j + c: three shifts replace four zero-extensions (shuffle
// uops, which compete with the permutes). The sums of a 64-cell group are
// therefore held in that interleaved order and put back in cell order once per
// block, after every table has added in.

// Returns the entry of the table in kUnits register units `t` picked by the low 7
// bits of `idx` (bits above are ignored); bit 5 picks the odd unit, bit 6 the
// upper pair.
template <std::size_t kUnits, class DF>
HWY_INLINE hn::Vec<DF> LookupLowBits(DF df, const hn::Vec<DF>* t,
                                     hn::Vec<hn::RebindToSigned<DF>> idx,
                                     hn::Vec<hn::RebindToSigned<DF>> bit5,
                                     hn::Vec<hn::RebindToSigned<DF>> bit6) {
  // The lane argument of LookupInUnit is unused on AVX-512.
  auto value = LookupInUnit(df, t, 0, idx, 0);
  if (kUnits >= 2) {
    const auto in_odd = hn::RebindMask(df, hn::TestBit(idx, bit5));
    value = hn::IfThenElse(in_odd, LookupInUnit(df, t, 1, idx, 0), value);
  }
  if (kUnits >= 3) {
    auto upper = LookupInUnit(df, t, 2, idx, 0);
    if (kUnits == 4) {
      const auto in_odd = hn::RebindMask(df, hn::TestBit(idx, bit5));
      upper = hn::IfThenElse(in_odd, LookupInUnit(df, t, 3, idx, 0), upper);
    }
    value = hn::IfThenElse(hn::RebindMask(df, hn::TestBit(idx, bit6)), upper, value);
  }
  return value;
}

// Puts the four interleaved sum vectors of a 64-cell group (a[c] lane j = cell
// 4j + c) back in cell order (out[m] lane l = cell 16m + l), with eight two-table
// permutes. Position 16c + j goes to 4j + c: the 6-bit position rotates left by 2,
// so applying this three times is the identity and twice is its inverse.
template <class DF>
HWY_INLINE void Deinterleave4(DF /*df*/, const hn::Vec<DF>* a, hn::Vec<DF>* out) {
  // Stage 1: pairs (cells 4j, 4j + 1) and (4j + 2, 4j + 3) for j in two groups of 4.
  const __m512i pair_lo = _mm512_setr_epi32(0, 16, 1, 17, 2, 18, 3, 19, 4, 20, 5, 21, 6, 22, 7, 23);
  const __m512i pair_hi =
      _mm512_setr_epi32(8, 24, 9, 25, 10, 26, 11, 27, 12, 28, 13, 29, 14, 30, 15, 31);
  // Stage 2: out lane l takes pair element l % 4 of group l / 4.
  const __m512i quad_lo = _mm512_setr_epi32(0, 1, 16, 17, 2, 3, 18, 19, 4, 5, 20, 21, 6, 7, 22, 23);
  const __m512i quad_hi =
      _mm512_setr_epi32(8, 9, 24, 25, 10, 11, 26, 27, 12, 13, 28, 29, 14, 15, 30, 31);
  const __m512 x01 = _mm512_permutex2var_ps(a[0].raw, pair_lo, a[1].raw);  // cells 0-31: 0,1,4,5…
  const __m512 x23 = _mm512_permutex2var_ps(a[0].raw, pair_hi, a[1].raw);  // cells 32-63
  const __m512 y01 = _mm512_permutex2var_ps(a[2].raw, pair_lo, a[3].raw);  // cells 0-31: 2,3,6,7…
  const __m512 y23 = _mm512_permutex2var_ps(a[2].raw, pair_hi, a[3].raw);
  out[0].raw = _mm512_permutex2var_ps(x01, quad_lo, y01);
  out[1].raw = _mm512_permutex2var_ps(x01, quad_hi, y01);
  out[2].raw = _mm512_permutex2var_ps(x23, quad_lo, y23);
  out[3].raw = _mm512_permutex2var_ps(x23, quad_hi, y23);
}

// SumLookupsPermute for 8-bit bins on AVX-512, 64 cells per table load.
template <std::size_t kUnits>
HWY_INLINE float SumLookupsPacked(const std::uint8_t* const* HWY_RESTRICT bins,
                                  const float* const* HWY_RESTRICT tables, std::size_t count,
                                  std::size_t entries, std::size_t n,
                                  const float* HWY_RESTRICT weights, float* HWY_RESTRICT sums) {
  using DF = hn::ScalableTag<float>;
  const DF df;
  const hn::RebindToSigned<DF> di;
  using V = hn::Vec<DF>;
  constexpr std::size_t N = 16;
  constexpr std::size_t kGroups = kSumBlock / 4;  // 64-cell groups per block
  constexpr std::size_t kVectors = kUnits * kVectorsPerUnit;
  HWY_ALIGN float units[kTableGroup * kVectors * N];
  const auto bit5 = hn::Set(di, 0x20);
  const auto bit6 = hn::Set(di, 0x40);
  float result = -std::numeric_limits<float>::infinity();
  std::size_t first = 0;
  do {
    const std::size_t group = count - first < kTableGroup ? count - first : kTableGroup;
    const bool last = first + group == count;
    StageTableUnits<kUnits>(df, tables + first, group, entries, units);
    auto vmax = hn::Set(df, -std::numeric_limits<float>::infinity());
    std::size_t i = 0;
    for (; i + kSumBlock * N <= n; i += kSumBlock * N) {
      V acc[kSumBlock];  // acc[4g + c] lane j: cell 64g + 4j + c of the block
      if (first == 0) {
        for (std::size_t b = 0; b < kSumBlock; ++b) acc[b] = hn::Zero(df);
      } else {
        // Interleaving is Deinterleave4 applied twice (see there).
        for (std::size_t g = 0; g < kGroups; ++g) {
          V stored[4], half[4];
          for (std::size_t m = 0; m < 4; ++m) stored[m] = hn::LoadU(df, sums + i + 64 * g + 16 * m);
          Deinterleave4(df, stored, half);
          Deinterleave4(df, half, acc + 4 * g);
        }
      }
      for (std::size_t k = 0; k < group; ++k) {
        V t[kVectors];
        for (std::size_t v = 0; v < kVectors; ++v) {
          t[v] = hn::Load(df, units + (k * kVectors + v) * N);
        }
        const std::uint8_t* HWY_RESTRICT b_k = bins[first + k] + i;
        for (std::size_t g = 0; g < kGroups; ++g) {
          const auto packed = hn::LoadU(di, reinterpret_cast<const std::int32_t*>(b_k + 64 * g));
          acc[4 * g + 0] =
              hn::Add(acc[4 * g + 0], LookupLowBits<kUnits>(df, t, packed, bit5, bit6));
          acc[4 * g + 1] = hn::Add(
              acc[4 * g + 1], LookupLowBits<kUnits>(df, t, hn::ShiftRight<8>(packed), bit5, bit6));
          acc[4 * g + 2] = hn::Add(
              acc[4 * g + 2], LookupLowBits<kUnits>(df, t, hn::ShiftRight<16>(packed), bit5, bit6));
          acc[4 * g + 3] = hn::Add(
              acc[4 * g + 3], LookupLowBits<kUnits>(df, t, hn::ShiftRight<24>(packed), bit5, bit6));
        }
      }
      for (std::size_t g = 0; g < kGroups; ++g) {
        V out[4];
        Deinterleave4(df, acc + 4 * g, out);
        for (std::size_t m = 0; m < 4; ++m) {
          float* at = sums + i + 64 * g + 16 * m;
          hn::StoreU(out[m], df, at);
          if (last) vmax = MaxWhere(df, vmax, out[m], hn::LoadU(df, weights + (at - sums)));
        }
      }
    }
    SumLookupsRest<kUnits>(df, units, bins, tables, first, group, i, n, weights, sums, last, vmax,
                           result);
    first += group;
  } while (first < count);
  return result;
}

// Tables of at most 64 entries go further: each float splits into its low and high
// 16-bit halves, and vpermt2w picks a half from a 64-word table (two registers)
// for 32 cells at once, indexed by the low 6 bits of each 16-bit lane. The loaded
// bytes, read as 16-bit lanes, index the even cells; shifted right by 8, the odd
// ones. Per 64 cells and table: one load, one shift, four word permutes and four
// unpacks that rebuild the floats bit for bit, against eight float permutes, four
// tests and four blends above.

// Returns the low (kHigh = false) or high halves of table entries 0 … 63 as 64 words
// in two registers: `w` lo = entries 0-31, hi = 32-63.
template <bool kHigh>
HWY_INLINE void TableHalves(const float* HWY_RESTRICT padded, __m512i* w) {
  const __m512i pick = kHigh ? _mm512_setr_epi32(0x00030001, 0x00070005, 0x000B0009, 0x000F000D,
                                                 0x00130011, 0x00170015, 0x001B0019, 0x001F001D,
                                                 0x00230021, 0x00270025, 0x002B0029, 0x002F002D,
                                                 0x00330031, 0x00370035, 0x003B0039, 0x003F003D)
                             : _mm512_setr_epi32(0x00020000, 0x00060004, 0x000A0008, 0x000E000C,
                                                 0x00120010, 0x00160014, 0x001A0018, 0x001E001C,
                                                 0x00220020, 0x00260024, 0x002A0028, 0x002E002C,
                                                 0x00320030, 0x00360034, 0x003A0038, 0x003E003C);
  for (int h = 0; h < 2; ++h) {
    const __m512i a = _mm512_load_si512(padded + 32 * h);
    const __m512i b = _mm512_load_si512(padded + 32 * h + 16);
    w[h] = _mm512_permutex2var_epi16(a, pick, b);
  }
}

// Puts the four sum vectors of a 64-cell group in word-permute order (f[0] lane
// 4k + t = cell 16k + 2t, f[1] = 16k + 8 + 2t, f[2] = 16k + 1 + 2t, f[3] =
// 16k + 9 + 2t) back in cell order (out[m] lane l = cell 16m + l).
HWY_INLINE void WordOrderToCells(const __m512* f, __m512* out) {
  const __m512 p0 = _mm512_unpacklo_ps(f[0], f[2]);  // block k: cells 16k + 0 … 3
  const __m512 p1 = _mm512_unpackhi_ps(f[0], f[2]);  // 16k + 4 … 7
  const __m512 p2 = _mm512_unpacklo_ps(f[1], f[3]);  // 16k + 8 … 11
  const __m512 p3 = _mm512_unpackhi_ps(f[1], f[3]);  // 16k + 12 … 15
  // Transpose the 4 × 4 matrix of 128-bit blocks.
  const __m512 q0 = _mm512_shuffle_f32x4(p0, p1, _MM_SHUFFLE(1, 0, 1, 0));
  const __m512 q1 = _mm512_shuffle_f32x4(p0, p1, _MM_SHUFFLE(3, 2, 3, 2));
  const __m512 q2 = _mm512_shuffle_f32x4(p2, p3, _MM_SHUFFLE(1, 0, 1, 0));
  const __m512 q3 = _mm512_shuffle_f32x4(p2, p3, _MM_SHUFFLE(3, 2, 3, 2));
  out[0] = _mm512_shuffle_f32x4(q0, q2, _MM_SHUFFLE(2, 0, 2, 0));
  out[1] = _mm512_shuffle_f32x4(q0, q2, _MM_SHUFFLE(3, 1, 3, 1));
  out[2] = _mm512_shuffle_f32x4(q1, q3, _MM_SHUFFLE(2, 0, 2, 0));
  out[3] = _mm512_shuffle_f32x4(q1, q3, _MM_SHUFFLE(3, 1, 3, 1));
}

// The inverse of WordOrderToCells.
HWY_INLINE void CellsToWordOrder(const __m512* in, __m512* f) {
  const __m512 q0 = _mm512_shuffle_f32x4(in[0], in[1], _MM_SHUFFLE(1, 0, 1, 0));
  const __m512 q1 = _mm512_shuffle_f32x4(in[0], in[1], _MM_SHUFFLE(3, 2, 3, 2));
  const __m512 q2 = _mm512_shuffle_f32x4(in[2], in[3], _MM_SHUFFLE(1, 0, 1, 0));
  const __m512 q3 = _mm512_shuffle_f32x4(in[2], in[3], _MM_SHUFFLE(3, 2, 3, 2));
  const __m512 p0 = _mm512_shuffle_f32x4(q0, q2, _MM_SHUFFLE(2, 0, 2, 0));
  const __m512 p1 = _mm512_shuffle_f32x4(q0, q2, _MM_SHUFFLE(3, 1, 3, 1));
  const __m512 p2 = _mm512_shuffle_f32x4(q1, q3, _MM_SHUFFLE(2, 0, 2, 0));
  const __m512 p3 = _mm512_shuffle_f32x4(q1, q3, _MM_SHUFFLE(3, 1, 3, 1));
  f[0] = _mm512_shuffle_ps(p0, p1, _MM_SHUFFLE(2, 0, 2, 0));
  f[2] = _mm512_shuffle_ps(p0, p1, _MM_SHUFFLE(3, 1, 3, 1));
  f[1] = _mm512_shuffle_ps(p2, p3, _MM_SHUFFLE(2, 0, 2, 0));
  f[3] = _mm512_shuffle_ps(p2, p3, _MM_SHUFFLE(3, 1, 3, 1));
}

// SumLookups for 8-bit bins and at most 64 entries on AVX-512, by word permutes.
HWY_INLINE float SumLookupsWords(const std::uint8_t* const* HWY_RESTRICT bins,
                                 const float* const* HWY_RESTRICT tables, std::size_t count,
                                 std::size_t entries, std::size_t n,
                                 const float* HWY_RESTRICT weights, float* HWY_RESTRICT sums) {
  using DF = hn::ScalableTag<float>;
  const DF df;
  using V = hn::Vec<DF>;
  constexpr std::size_t N = 16;
  constexpr std::size_t kGroups = kSumBlock / 4;  // 64-cell groups per block
  // Per table: low halves (2 registers), then high halves (2).
  HWY_ALIGN __m512i halves[kTableGroup * 4];
  const std::size_t blocks_end = n / (kSumBlock * N) * (kSumBlock * N);
  float result = -std::numeric_limits<float>::infinity();
  std::size_t first = 0;
  do {
    const std::size_t group = count - first < kTableGroup ? count - first : kTableGroup;
    const bool last = first + group == count;
    for (std::size_t k = 0; k < group; ++k) {
      HWY_ALIGN float padded[64] = {};
      std::memcpy(padded, tables[first + k], entries * sizeof(float));
      TableHalves<false>(padded, halves + 4 * k);
      TableHalves<true>(padded, halves + 4 * k + 2);
    }
    auto vmax = hn::Set(df, -std::numeric_limits<float>::infinity());
    for (std::size_t i = 0; i < blocks_end; i += kSumBlock * N) {
      __m512 acc[kSumBlock];  // acc[4g + c]: group g in word-permute order
      for (std::size_t g = 0; g < kGroups; ++g) {
        if (first == 0) {
          for (std::size_t c = 0; c < 4; ++c) acc[4 * g + c] = _mm512_setzero_ps();
        } else {
          __m512 stored[4];
          for (std::size_t m = 0; m < 4; ++m) {
            stored[m] = _mm512_loadu_ps(sums + i + 64 * g + 16 * m);
          }
          CellsToWordOrder(stored, acc + 4 * g);
        }
      }
      for (std::size_t k = 0; k < group; ++k) {
        const __m512i lo0 = halves[4 * k], lo1 = halves[4 * k + 1];
        const __m512i hi0 = halves[4 * k + 2], hi1 = halves[4 * k + 3];
        const std::uint8_t* HWY_RESTRICT b_k = bins[first + k] + i;
        for (std::size_t g = 0; g < kGroups; ++g) {
          const __m512i even = _mm512_loadu_si512(b_k + 64 * g);
          const __m512i odd = _mm512_srli_epi16(even, 8);
          const __m512i lo_even = _mm512_permutex2var_epi16(lo0, even, lo1);
          const __m512i hi_even = _mm512_permutex2var_epi16(hi0, even, hi1);
          const __m512i lo_odd = _mm512_permutex2var_epi16(lo0, odd, lo1);
          const __m512i hi_odd = _mm512_permutex2var_epi16(hi0, odd, hi1);
          __m512* a = acc + 4 * g;
          a[0] = _mm512_add_ps(a[0], _mm512_castsi512_ps(_mm512_unpacklo_epi16(lo_even, hi_even)));
          a[1] = _mm512_add_ps(a[1], _mm512_castsi512_ps(_mm512_unpackhi_epi16(lo_even, hi_even)));
          a[2] = _mm512_add_ps(a[2], _mm512_castsi512_ps(_mm512_unpacklo_epi16(lo_odd, hi_odd)));
          a[3] = _mm512_add_ps(a[3], _mm512_castsi512_ps(_mm512_unpackhi_epi16(lo_odd, hi_odd)));
        }
      }
      for (std::size_t g = 0; g < kGroups; ++g) {
        __m512 out[4];
        WordOrderToCells(acc + 4 * g, out);
        for (std::size_t m = 0; m < 4; ++m) {
          const std::size_t at = i + 64 * g + 16 * m;
          hn::StoreU(V{out[m]}, df, sums + at);
          if (last) vmax = MaxWhere(df, vmax, V{out[m]}, hn::LoadU(df, weights + at));
        }
      }
    }
    if (last) result = MaxOfLanesAnd(df, vmax, result);
    first += group;
  } while (first < count);
  // The rest, fewer than kSumBlock vectors, one vector at a time.
  const float rest =
      SumLookupsPermute<2>(bins, tables, count, entries, blocks_end, n, weights, sums);
  return rest > result ? rest : result;
}
