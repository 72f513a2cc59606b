#include "kernels/reference_kernels.h"

#include <cmath>
#include <limits>

#include "kernels/belief_kernels.h"

namespace amloc::kernels::reference {

void AddShiftedScaled(const float* src, float* dst, std::size_t n, std::ptrdiff_t shift,
                      float weight) {
  const auto sn = static_cast<std::ptrdiff_t>(n);
  for (std::ptrdiff_t i = 0; i < sn; ++i) {
    const std::ptrdiff_t j = i - shift;
    if (j >= 0 && j < sn) dst[i] += weight * src[j];
  }
}

void SlidingWeightedSum(const float* const* sources, const float* weights, std::size_t taps,
                        std::size_t outputs, std::size_t n, float* const* dsts) {
  for (std::size_t g = 0; g < outputs; ++g) {
    for (std::size_t i = 0; i < n; ++i) {
      float sum = 0.0f;
      for (std::size_t j = 0; j < taps; ++j) sum += weights[j] * sources[g + taps - 1 - j][i];
      dsts[g][i] = sum;
    }
  }
}

void ShiftedWeightedSum(const float* src, std::size_t n_src, const std::ptrdiff_t* shifts,
                        const float* weights, std::size_t count, std::size_t n, float* dst) {
  for (std::size_t i = 0; i < n; ++i) {
    float sum = 0.0f;
    for (std::size_t k = 0; k < count; ++k) {
      const std::ptrdiff_t j = static_cast<std::ptrdiff_t>(i) - shifts[k];
      if (j >= 0 && j < static_cast<std::ptrdiff_t>(n_src)) sum += weights[k] * src[j];
    }
    dst[i] = sum;
  }
}

void ApplyMask(float* row, const std::uint8_t* mask, std::size_t n) {
  for (std::size_t i = 0; i < n; ++i) {
    if (mask[i] == 0) row[i] = 0.0f;
  }
}

double Sum(const float* row, std::size_t n) {
  double total = 0.0;
  for (std::size_t i = 0; i < n; ++i) total += static_cast<double>(row[i]);
  return total;
}

double MaskAndSum(float* row, const std::uint8_t* mask, std::size_t n) {
  ApplyMask(row, mask, n);
  return Sum(row, n);
}

void Scale(float* row, std::size_t n, float factor) {
  for (std::size_t i = 0; i < n; ++i) row[i] *= factor;
}

double EntropySum(const float* p, std::size_t n) {
  double total = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    if (p[i] > 0.0f) {
      const double v = static_cast<double>(p[i]);
      total -= v * std::log(v);
    }
  }
  return total;
}

void WeightedSum(const float* const* sources, const float* weights, std::size_t count,
                 std::size_t n, float* dst) {
  for (std::size_t i = 0; i < n; ++i) {
    float sum = 0.0f;
    for (std::size_t k = 0; k < count; ++k) sum += weights[k] * sources[k][i];
    dst[i] = sum;
  }
}

void AddLookup(const std::uint8_t* bins, const float* table, std::size_t n, float* acc) {
  for (std::size_t i = 0; i < n; ++i) acc[i] += table[bins[i]];
}

void AddLookup(const std::uint16_t* bins, const float* table, std::size_t n, float* acc) {
  for (std::size_t i = 0; i < n; ++i) acc[i] += table[bins[i]];
}

float MaxWherePositive(const float* values, const float* weights, std::size_t n) {
  float result = -std::numeric_limits<float>::infinity();
  for (std::size_t i = 0; i < n; ++i) {
    if (weights[i] > 0.0f && values[i] > result) result = values[i];
  }
  return result;
}

void MultiplyByExp(float* bel, const float* log_lik, std::size_t n, float offset, float scale) {
  for (std::size_t i = 0; i < n; ++i) {
    const float scaled = bel[i] * scale;
    const float product = scaled * std::exp(log_lik[i] - offset);
    bel[i] = product < kFlushToZero ? 0.0f : product;
  }
}

namespace {

template <typename Bin>
float SumLookupsT(const Bin* const* bins, const float* const* tables, std::size_t count,
                  std::size_t n, const float* weights, float* sums) {
  float result = -std::numeric_limits<float>::infinity();
  for (std::size_t i = 0; i < n; ++i) {
    float sum = 0.0f;
    for (std::size_t k = 0; k < count; ++k) sum += tables[k][bins[k][i]];
    sums[i] = sum;
    if (weights[i] > 0.0f && sum > result) result = sum;
  }
  return result;
}

}  // namespace

float SumLookups(const std::uint8_t* const* bins, const float* const* tables, std::size_t count,
                 std::size_t /*entries*/, std::size_t n, const float* weights, float* sums) {
  return SumLookupsT(bins, tables, count, n, weights, sums);
}

float SumLookups(const std::uint16_t* const* bins, const float* const* tables, std::size_t count,
                 std::size_t /*entries*/, std::size_t n, const float* weights, float* sums) {
  return SumLookupsT(bins, tables, count, n, weights, sums);
}

void AccumulateHistogram(const std::uint8_t* bins, const float* values, std::size_t n,
                         double* hist) {
  for (std::size_t i = 0; i < n; ++i) {
    if (values[i] != 0.0f) hist[bins[i]] += values[i];
  }
}

void AccumulateHistogram(const std::uint16_t* bins, const float* values, std::size_t n,
                         double* hist) {
  for (std::size_t i = 0; i < n; ++i) {
    if (values[i] != 0.0f) hist[bins[i]] += values[i];
  }
}

void AccumulateAsDouble(const float* values, std::size_t n, double* sums) {
  for (std::size_t i = 0; i < n; ++i) sums[i] += values[i];
}

void AddGroupSums(const double* rows, std::size_t width, const std::uint32_t* cells,
                  std::uint32_t first, const CellGroup* groups, std::size_t count, double* sums) {
  std::uint32_t begin = first;
  for (std::size_t g = 0; g < count; ++g) {
    for (std::size_t j = 0; j < width; ++j) {
      double acc = 0;
      for (std::uint32_t i = begin; i < groups[g].end; ++i) acc += rows[cells[i] * width + j];
      sums[groups[g].bin * width + j] += groups[g].sign * acc;
    }
    begin = groups[g].end;
  }
}

}  // namespace amloc::kernels::reference
