// The kernel of the exact expected entropy: the belief mass per expected-range
// bin, A_d = Σ_{i: bins[i] = d} values[i] (docs/model.md §1).
//
// Dispatched at run time like belief_kernels.h. A scatter-add has no profitable
// SIMD form on these targets; the vector code skips runs of zero mass a whole
// vector at a time (most of a concentrated belief) and adds the rest in scalar
// order, so every target gives the reference's bits.
#ifndef AMLOC_KERNELS_HISTOGRAM_KERNELS_H_
#define AMLOC_KERNELS_HISTOGRAM_KERNELS_H_

#include <cstddef>
#include <cstdint>

namespace amloc::kernels {

// hist[bins[i]] += values[i] in double, in index order, skipping zero values.
// Every bins[i] must index into `hist`.
void AccumulateHistogram(const std::uint8_t* bins, const float* values, std::size_t n,
                         double* hist);
// hist[bins[i]] += values[i] for 16-bit bins.
void AccumulateHistogram(const std::uint16_t* bins, const float* values, std::size_t n,
                         double* hist);

// sums[i] += values[i] in double for i < n: the θ prefix sums of the exact
// expected entropy's sweep. Each sum is one exact conversion and one rounded
// addition, so every target gives the reference's bits.
void AccumulateAsDouble(const float* values, std::size_t n, double* sums);

// Cells [previous group's end, end) of a list add sign · their rows to bin `bin`.
struct CellGroup {
  std::uint32_t end;
  std::uint16_t bin;
  std::int16_t sign;  // +1 or −1
};

// For each of the `count` groups, the first starting at cells[first]:
// sums[bin · width + j] += sign · Σ_{cells c of the group} rows[c · width + j] for
// j < width, each lane's sum formed in double in the cells' order, then added (the
// sign makes an exact product): the exact sweep's sums of every sensor of a ring at
// once. Lanes are independent, so every target gives the reference's bits.
void AddGroupSums(const double* rows, std::size_t width, const std::uint32_t* cells,
                  std::uint32_t first, const CellGroup* groups, std::size_t count, double* sums);

}  // namespace amloc::kernels

#endif  // AMLOC_KERNELS_HISTOGRAM_KERNELS_H_
