// Row kernels of the Markov filter: the hot loops of the motion update
// (shifted, weighted row accumulation), the sensor update (likelihood lookup,
// exponentiation), normalization and entropy.
//
// Every function works on one contiguous row of `n` elements given by raw
// pointers; rows may be any length and need not be aligned (rows of the belief
// are 64-byte aligned and padded, which makes the loads aligned in practice).
// Each is dispatched at run time to the best SIMD target of the machine
// (Highway: AVX-512, AVX2, SSE4, or scalar) and has a plain scalar twin in
// reference_kernels.h with the same contract, the reference for tests.
#ifndef AMLOC_KERNELS_BELIEF_KERNELS_H_
#define AMLOC_KERNELS_BELIEF_KERNELS_H_

#include <cstddef>
#include <cstdint>

namespace amloc::kernels {

// Products below this are stored as exact zeros by MultiplyByExp, so beliefs carry
// no denormals and empty rows can be skipped; the mass lost is below n·1e-30.
inline constexpr float kFlushToZero = 1e-30f;

// dst[i] += weight · src[i − shift] for every i in [0, n) with 0 ≤ i − shift < n;
// other dst[i] are unchanged. `src` and `dst` must not overlap.
void AddShiftedScaled(const float* src, float* dst, std::size_t n, std::ptrdiff_t shift,
                      float weight);

// dst[i] = Σ_k weights[k] · sources[k][i] for i in [0, n), summed in order k = 0, 1, …
// (overwrites dst). One pass instead of `count` accumulations; `dst` must not
// overlap any source. count = 0 stores zeros.
void WeightedSum(const float* const* sources, const float* weights, std::size_t count,
                 std::size_t n, float* dst);

// row[i] = 0 where mask[i] == 0; other elements are unchanged.
void ApplyMask(float* row, const std::uint8_t* mask, std::size_t n);

// Returns Σ row[i], accumulated in double in a fixed order (repeatable bit for bit
// on one SIMD target). Relative error ≤ n·2^-53 against the exact sum.
double Sum(const float* row, std::size_t n);

// row[i] *= factor.
void Scale(float* row, std::size_t n, float factor);

// Returns Σ −p[i]·ln p[i] over p[i] > 0 (0·ln 0 = 0), each term and the sum in
// double, in a fixed order. Each term has relative error ≤ 1e-15 (double
// logarithm), so expected entropies built on it agree to 1e-9 and better.
double EntropySum(const float* p, std::size_t n);

// acc[i] += table[bins[i]]. Every bins[i] must index into `table`.
void AddLookup(const std::uint8_t* bins, const float* table, std::size_t n, float* acc);
// acc[i] += table[bins[i]] for 16-bit bins.
void AddLookup(const std::uint16_t* bins, const float* table, std::size_t n, float* acc);

// Returns max values[i] over i with weights[i] > 0, or −infinity when there is none.
float MaxWherePositive(const float* values, const float* weights, std::size_t n);

// bel[i] *= exp(log_lik[i] − offset), and results below kFlushToZero become 0.
// Callers pass offset ≥ max log_lik so the factor is at most 1. Relative error of
// each product ≤ 1e-6 (float exponential).
void MultiplyByExp(float* bel, const float* log_lik, std::size_t n, float offset);

// Returns the name of the SIMD target the dispatcher picks on this machine.
const char* ActiveTargetName();

}  // namespace amloc::kernels

#endif  // AMLOC_KERNELS_BELIEF_KERNELS_H_
