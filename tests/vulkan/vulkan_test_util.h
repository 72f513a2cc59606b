// Shared pieces of the Vulkan tests: a Vulkan-device probe (tests skip only where
// there is no Vulkan device at all), synthetic grids, tables and beliefs, and the
// normalized error used to compare backends.
#ifndef AMLOC_TESTS_VULKAN_VULKAN_TEST_UTIL_H_
#define AMLOC_TESTS_VULKAN_VULKAN_TEST_UTIL_H_

#include <cstdint>
#include <cstdio>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "engine/common/aligned_buffer.h"
#include "engine/filter/markov_filter.h"
#include "engine/grid/belief.h"
#include "engine/map/grid_map.h"
#include "engine/sensor/range_table.h"
#include "engine/vulkan/vulkan_backend.h"

namespace amloc::testing {

// Returns "" when a Vulkan device exists, else why the tests must skip.
std::string VulkanSkipReason();

// Returns from the test case, with a warning, where no Vulkan device exists.
#define AMLOC_SKIP_WITHOUT_VULKAN()                \
  do {                                             \
    const std::string reason = VulkanSkipReason(); \
    if (!reason.empty()) {                         \
      WARN(reason);                                \
      std::printf("%s\n", reason.c_str());         \
      return;                                      \
    }                                              \
  } while (0)

// A synthetic grid: free mask (≈85% free, padding 0) and `num_tables` range tables of
// random bins (0 on non-free cells and padding) with `num_bins` bins (> 256 → uint16).
struct SyntheticGrid {
  GridGeometry geometry;
  AlignedBuffer<std::uint8_t> free_mask;
  std::shared_ptr<RangeTableSet> tables;
};
SyntheticGrid MakeSyntheticGrid(int nx, int ny, int ntheta, int num_bins, int num_tables,
                                std::uint32_t seed);

// Beliefs over the grid's free cells, normalised: random everywhere, a few random
// cells, or a Gaussian blob.
Belief RandomBelief(const SyntheticGrid& grid, std::uint32_t seed);
Belief SparseBelief(const SyntheticGrid& grid, int cells, std::uint32_t seed);
Belief BlobBelief(const SyntheticGrid& grid, double cx, double cy, double sigma_cells);

// A belief the backends are compared on, and its name in the output.
struct NamedBelief {
  std::string name;
  Belief belief;
};

// Returns Σ (a − b)² / Σ b² over the real cells (0 when both are zero).
double Nmse(const Belief& a, const Belief& b);

// Returns "f32" for float partials, else "f64" (for the printed comparisons).
inline const char* Partials(bool float_partials) { return float_partials ? "f32" : "f64"; }

// Returns a Vulkan backend allowed on CPU devices (lavapipe), with float partials
// when `float_partials`; fails the test on error.
std::unique_ptr<vulkan::VulkanBackend> MakeVulkan(const SyntheticGrid& grid, bool float_partials,
                                                  bool profile = false);

// A 4 m × 3 m room (5 cm pixels) with walls and two boxes, asymmetric so the sonar
// ring tells poses apart, on a 10 cm grid of `ntheta` angles, with the default
// sonar ring's model.
struct RoomWorld {
  std::shared_ptr<const GridMap> grid_map;
  std::shared_ptr<const SensorModel> model;
};
RoomWorld MakeRoomWorld(int ntheta);

// Returns the readings the rig would see at `truth` (the expected ranges of its cell).
std::vector<double> RoomReadings(const RoomWorld& world, const Pose2& truth);

}  // namespace amloc::testing

#endif  // AMLOC_TESTS_VULKAN_VULKAN_TEST_UTIL_H_
