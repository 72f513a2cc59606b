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

void MultiplyByExp(float* bel, const float* log_lik, std::size_t n, float offset) {
  for (std::size_t i = 0; i < n; ++i) {
    const float product = bel[i] * std::exp(log_lik[i] - offset);
    bel[i] = product < kFlushToZero ? 0.0f : product;
  }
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

}  // namespace amloc::kernels::reference
