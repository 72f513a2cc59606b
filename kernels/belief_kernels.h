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

// dsts[g][i] = Σ_j weights[j] · sources[g + taps − 1 − j][i] for g < outputs and i in
// [0, n), summed in order j = 0 … taps − 1: per output, the bits of WeightedSum over
// sources g + taps − 1, g + taps − 2, …, g. A sliding window: `outputs` sums read
// outputs + taps − 1 sources once per element, instead of outputs · taps. No dst
// may overlap a source.
void SlidingWeightedSum(const float* const* sources, const float* weights, std::size_t taps,
                        std::size_t outputs, std::size_t n, float* const* dsts);

// dst[i] = Σ_j weights[j] · src[i − shifts[j]] for i in [0, n), over the taps j with
// 0 ≤ i − shifts[j] < n_src, in order j, each term a multiply-add onto the sum of the
// ones before it from 0 (dst[i] = 0 where no tap applies). With n_src = n these are
// the bits of zeroing dst and calling AddShiftedScaled once per tap in order, in one
// pass. `dst` must not overlap `src`.
void ShiftedWeightedSum(const float* src, std::size_t n_src, const std::ptrdiff_t* shifts,
                        const float* weights, std::size_t count, std::size_t n, float* dst);

// row[i] = 0 where mask[i] == 0; other elements are unchanged.
void ApplyMask(float* row, const std::uint8_t* mask, std::size_t n);

// Returns Σ row[i], accumulated in double in a fixed order (repeatable bit for bit
// on one SIMD target). Relative error ≤ n·2^-53 against the exact sum.
double Sum(const float* row, std::size_t n);

// ApplyMask then Sum in one pass: the same bits as the two calls.
double MaskAndSum(float* row, const std::uint8_t* mask, std::size_t n);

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

// sums[i] = Σ_k tables[k][bins[k][i]] for i in [0, n), added in float from 0 in the
// order k = 0, 1, …, count − 1 (the same bits as zeroing sums and calling AddLookup
// once per table in order; count = 0 stores zeros). Returns max sums[i] over i with
// weights[i] > 0, or −infinity when there is none (MaxWherePositive of the result).
// Every bins[k][i] must be below `entries`, and each table must hold `entries`
// floats; bins, tables and weights must not overlap sums. Tables of up to 128
// entries (AVX-512) or 32 (AVX2) are held in registers, larger ones gathered.
float SumLookups(const std::uint8_t* const* bins, const float* const* tables, std::size_t count,
                 std::size_t entries, std::size_t n, const float* weights, float* sums);
// SumLookups for 16-bit bins.
float SumLookups(const std::uint16_t* const* bins, const float* const* tables, std::size_t count,
                 std::size_t entries, std::size_t n, const float* weights, float* sums);

// Returns max values[i] over i with weights[i] > 0, or −infinity when there is none.
float MaxWherePositive(const float* values, const float* weights, std::size_t n);

// bel[i] *= exp(log_lik[i] − offset), and results below kFlushToZero become 0.
// Callers pass offset ≥ max log_lik where bel > 0, so the factor is at most 1;
// elsewhere log_lik − offset is taken as at most 0, so a zero bel stays 0. Relative error of
// each product ≤ 1e-6 (float exponential).
// With `scale`, bel is first multiplied by it (rounded, as Scale would): the bits
// of Scale then MultiplyByExp in one pass.
void MultiplyByExp(float* bel, const float* log_lik, std::size_t n, float offset,
                   float scale = 1.0f);

// Returns the name of the SIMD target the dispatcher picks on this machine.
const char* ActiveTargetName();

}  // namespace amloc::kernels

#endif  // AMLOC_KERNELS_BELIEF_KERNELS_H_
