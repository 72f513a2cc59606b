// Highway implementation of histogram_kernels.h.
#include "kernels/histogram_kernels.h"

// clang-format off
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "kernels/histogram_kernels.cc"
#include "hwy/foreach_target.h"  // IWYU pragma: keep
#include "hwy/highway.h"
// clang-format on

HWY_BEFORE_NAMESPACE();
namespace amloc::kernels::HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

template <typename Bin>
HWY_INLINE void AccumulateHistogramT(const Bin* HWY_RESTRICT bins, const float* HWY_RESTRICT values,
                                     std::size_t n, double* HWY_RESTRICT hist) {
  const hn::ScalableTag<float> d;
  const std::size_t N = hn::Lanes(d);
  const auto zero = hn::Zero(d);
  std::size_t i = 0;
  for (; i + N <= n; i += N) {
    // A vector of zero mass adds nothing: skip it without touching the histogram.
    if (hn::AllTrue(d, hn::Eq(hn::LoadU(d, values + i), zero))) continue;
    for (std::size_t j = i; j < i + N; ++j) {
      if (values[j] != 0.0f) hist[bins[j]] += values[j];
    }
  }
  for (; i < n; ++i) {
    if (values[i] != 0.0f) hist[bins[i]] += values[i];
  }
}

void AccumulateHistogram8(const std::uint8_t* HWY_RESTRICT bins, const float* HWY_RESTRICT values,
                          std::size_t n, double* HWY_RESTRICT hist) {
  AccumulateHistogramT(bins, values, n, hist);
}

void AccumulateHistogram16(const std::uint16_t* HWY_RESTRICT bins, const float* HWY_RESTRICT values,
                           std::size_t n, double* HWY_RESTRICT hist) {
  AccumulateHistogramT(bins, values, n, hist);
}

void AccumulateAsDoubleT(const float* HWY_RESTRICT values, std::size_t n,
                         double* HWY_RESTRICT sums) {
  const hn::ScalableTag<double> dd;
  const hn::Rebind<float, decltype(dd)> df;  // half a vector of floats
  const std::size_t N = hn::Lanes(dd);
  std::size_t i = 0;
  for (; i + N <= n; i += N) {
    const auto promoted = hn::PromoteTo(dd, hn::LoadU(df, values + i));
    hn::StoreU(hn::Add(hn::LoadU(dd, sums + i), promoted), dd, sums + i);
  }
  for (; i < n; ++i) sums[i] += values[i];
}

// Lanes [j0, j0 + V·N) of one group's sums, held in registers.
template <int V, class D>
HWY_INLINE void AddGroupLanes(D d, const double* HWY_RESTRICT rows, std::size_t width,
                              const std::uint32_t* HWY_RESTRICT c,
                              const std::uint32_t* HWY_RESTRICT end, std::size_t j0, double sign,
                              double* HWY_RESTRICT sums) {
  const std::size_t N = hn::Lanes(d);
  hn::Vec<D> acc[V];
  for (int v = 0; v < V; ++v) acc[v] = hn::Zero(d);
  for (; c != end; ++c) {
    const double* row = rows + *c * width + j0;
    for (int v = 0; v < V; ++v) acc[v] = hn::Add(acc[v], hn::LoadU(d, row + v * N));
  }
  const auto s = hn::Set(d, sign);
  for (int v = 0; v < V; ++v) {
    double* out = sums + j0 + v * N;
    hn::StoreU(hn::Add(hn::LoadU(d, out), hn::Mul(s, acc[v])), d, out);
  }
}

void AddGroupSumsT(const double* HWY_RESTRICT rows, std::size_t width,
                   const std::uint32_t* HWY_RESTRICT cells, std::uint32_t first,
                   const CellGroup* HWY_RESTRICT groups, std::size_t count,
                   double* HWY_RESTRICT sums) {
  const hn::ScalableTag<double> d;
  const std::size_t N = hn::Lanes(d);
  const std::uint32_t* c = cells + first;
  for (std::size_t g = 0; g < count; ++g) {
    const std::uint32_t* end = cells + groups[g].end;
    double* out = sums + groups[g].bin * width;
    const double sign = groups[g].sign;
    std::size_t j = 0;
    for (; j + 4 * N <= width; j += 4 * N) AddGroupLanes<4>(d, rows, width, c, end, j, sign, out);
    for (; j + N <= width; j += N) AddGroupLanes<1>(d, rows, width, c, end, j, sign, out);
    for (; j < width; ++j) {
      double acc = 0;
      for (const std::uint32_t* i = c; i != end; ++i) acc += rows[*i * width + j];
      out[j] += sign * acc;
    }
    c = end;
  }
}

}  // namespace amloc::kernels::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace amloc::kernels {

HWY_EXPORT(AccumulateHistogram8);
HWY_EXPORT(AccumulateHistogram16);
HWY_EXPORT(AccumulateAsDoubleT);
HWY_EXPORT(AddGroupSumsT);

void AccumulateHistogram(const std::uint8_t* bins, const float* values, std::size_t n,
                         double* hist) {
  HWY_DYNAMIC_DISPATCH(AccumulateHistogram8)(bins, values, n, hist);
}

void AccumulateHistogram(const std::uint16_t* bins, const float* values, std::size_t n,
                         double* hist) {
  HWY_DYNAMIC_DISPATCH(AccumulateHistogram16)(bins, values, n, hist);
}

void AccumulateAsDouble(const float* values, std::size_t n, double* sums) {
  HWY_DYNAMIC_DISPATCH(AccumulateAsDoubleT)(values, n, sums);
}

void AddGroupSums(const double* rows, std::size_t width, const std::uint32_t* cells,
                  std::uint32_t first, const CellGroup* groups, std::size_t count, double* sums) {
  HWY_DYNAMIC_DISPATCH(AddGroupSumsT)(rows, width, cells, first, groups, count, sums);
}

}  // namespace amloc::kernels
#endif  // HWY_ONCE
