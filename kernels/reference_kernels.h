// Plain scalar twins of the kernels in belief_kernels.h: the same signatures and
// contracts, written as the simplest loops. They are the references the tests
// compare every compiled SIMD target against, and the baseline the benchmarks
// report speed-ups over. Not for production use: they are deliberately unoptimized.
#ifndef AMLOC_KERNELS_REFERENCE_KERNELS_H_
#define AMLOC_KERNELS_REFERENCE_KERNELS_H_

#include <cstddef>
#include <cstdint>

#include "kernels/histogram_kernels.h"

namespace amloc::kernels::reference {

// dst[i] += weight · src[i − shift] for every i in [0, n) with 0 ≤ i − shift < n.
void AddShiftedScaled(const float* src, float* dst, std::size_t n, std::ptrdiff_t shift,
                      float weight);

// dsts[g][i] = Σ_j weights[j] · sources[g + taps − 1 − j][i].
void SlidingWeightedSum(const float* const* sources, const float* weights, std::size_t taps,
                        std::size_t outputs, std::size_t n, float* const* dsts);

// dst[i] = Σ_j weights[j] · src[i − shifts[j]] over 0 ≤ i − shifts[j] < n_src, i < n.
void ShiftedWeightedSum(const float* src, std::size_t n_src, const std::ptrdiff_t* shifts,
                        const float* weights, std::size_t count, std::size_t n, float* dst);

// row[i] = 0 where mask[i] == 0.
void ApplyMask(float* row, const std::uint8_t* mask, std::size_t n);

// Returns Σ row[i], accumulated in double from i = 0 upwards.
double Sum(const float* row, std::size_t n);
double MaskAndSum(float* row, const std::uint8_t* mask, std::size_t n);

// row[i] *= factor.
void Scale(float* row, std::size_t n, float factor);

// Returns Σ −p[i]·ln p[i] over p[i] > 0, each term and the sum in double (std::log).
double EntropySum(const float* p, std::size_t n);

// acc[i] += table[bins[i]].
void WeightedSum(const float* const* sources, const float* weights, std::size_t count,
                 std::size_t n, float* dst);
void AddLookup(const std::uint8_t* bins, const float* table, std::size_t n, float* acc);
// acc[i] += table[bins[i]] for 16-bit bins.
void AddLookup(const std::uint16_t* bins, const float* table, std::size_t n, float* acc);

// sums[i] = Σ_k tables[k][bins[k][i]] in float from 0, k in order; returns max sums[i]
// over weights[i] > 0, or −infinity.
float SumLookups(const std::uint8_t* const* bins, const float* const* tables, std::size_t count,
                 std::size_t entries, std::size_t n, const float* weights, float* sums);
float SumLookups(const std::uint16_t* const* bins, const float* const* tables, std::size_t count,
                 std::size_t entries, std::size_t n, const float* weights, float* sums);

// Returns max values[i] over i with weights[i] > 0, or −infinity when there is none.
float MaxWherePositive(const float* values, const float* weights, std::size_t n);

// bel[i] *= std::exp(log_lik[i] − offset) in float; results below kFlushToZero
// become 0.
void MultiplyByExp(float* bel, const float* log_lik, std::size_t n, float offset,
                   float scale = 1.0f);

// hist[bins[i]] += values[i] in double, in index order, skipping zero values.
void AccumulateHistogram(const std::uint8_t* bins, const float* values, std::size_t n,
                         double* hist);
void AccumulateHistogram(const std::uint16_t* bins, const float* values, std::size_t n,
                         double* hist);

// sums[i] += values[i] in double.
void AccumulateAsDouble(const float* values, std::size_t n, double* sums);
// Every group's sums, group by group and lane by lane (histogram_kernels.h).
void AddGroupSums(const double* rows, std::size_t width, const std::uint32_t* cells,
                  std::uint32_t first, const CellGroup* groups, std::size_t count, double* sums);

}  // namespace amloc::kernels::reference

#endif  // AMLOC_KERNELS_REFERENCE_KERNELS_H_
