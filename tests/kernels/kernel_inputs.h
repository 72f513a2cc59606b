// Inputs shared by the kernel tests: the lengths every kernel runs at, random bin
// indices, and the bit patterns that "bit for bit" compares.
#ifndef AMLOC_TESTS_KERNELS_KERNEL_INPUTS_H_
#define AMLOC_TESTS_KERNELS_KERNEL_INPUTS_H_

#include <cstdint>
#include <cstring>
#include <random>
#include <vector>

namespace amloc::kernels {

// Lengths around every vector width and unroll factor, and two long ones.
inline constexpr std::size_t kSizes[] = {0,  1,  2,  3,  7,  8,   15,   16,
                                         17, 31, 32, 33, 63, 100, 1000, 4099};

// Returns the bits of `x`.
inline std::uint32_t Bits(float x) {
  std::uint32_t b;
  std::memcpy(&b, &x, sizeof b);
  return b;
}

// Returns the bits of `x`.
inline std::uint64_t Bits(double x) {
  std::uint64_t b;
  std::memcpy(&b, &x, sizeof b);
  return b;
}

// Returns `n` bin indices uniform in [0, num_bins).
template <typename Bin>
std::vector<Bin> RandomBins(std::mt19937& rng, std::size_t n, int num_bins) {
  std::uniform_int_distribution<int> bin(0, num_bins - 1);
  std::vector<Bin> b(n);
  for (Bin& x : b) x = static_cast<Bin>(bin(rng));
  return b;
}

}  // namespace amloc::kernels

#endif  // AMLOC_TESTS_KERNELS_KERNEL_INPUTS_H_
