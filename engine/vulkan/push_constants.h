// The push-constant structs of the filter shaders, declared once here and mirrored
// field for field in shaders/push_constants.glsl (std430: 4-byte scalars, no gaps).
#ifndef AMLOC_ENGINE_VULKAN_PUSH_CONSTANTS_H_
#define AMLOC_ENGINE_VULKAN_PUSH_CONSTANTS_H_

#include <cstdint>

namespace amloc::vulkan {

// The belief's padded layout and the workgroup tiling of one θ slice.
struct GridPush {
  std::uint32_t nx = 0;
  std::uint32_t ny = 0;
  std::uint32_t ntheta = 0;
  std::uint32_t row_stride = 0;
  std::uint32_t slice_stride = 0;
  std::uint32_t groups_x = 0;   // workgroups per slice
  std::uint32_t step_rows = 0;  // workgroup size / row_stride
  std::uint32_t step_cols = 0;  // workgroup size % row_stride
};
static_assert(sizeof(GridPush) == 32, "mirror of GridPush in push_constants.glsl");

// The log-likelihood pass over one run of beams that share a range table.
struct BeamPush {
  GridPush grid;
  std::uint32_t first_beam = 0;
  std::uint32_t beam_count = 0;
  std::uint32_t num_bins = 0;
  std::uint32_t accumulate = 0;  // 0: the first run starts from 0
};
static_assert(sizeof(BeamPush) == 48, "mirror of BeamPush in push_constants.glsl");

// The scaling pass, and the sensor update's last pass (beam_apply.comp: factor only).
struct ScalePush {
  GridPush grid;
  float factor = 1;
  std::uint32_t use_result = 0;  // 1: the factor of the last reduction instead
  std::uint32_t pad0 = 0;
  std::uint32_t pad1 = 0;
};
static_assert(sizeof(ScalePush) == 48, "mirror of ScalePush in push_constants.glsl");

// The final single-workgroup reductions.
struct ReducePush {
  std::uint32_t count = 0;  // partials to reduce
  std::uint32_t mode = 0;   // ReduceMode
  std::uint32_t pad0 = 0;
  std::uint32_t pad1 = 0;
};
static_assert(sizeof(ReducePush) == 16, "mirror of ReducePush in push_constants.glsl");

// The expected-range histogram passes.
struct HistogramPush {
  GridPush grid;
  std::uint32_t num_bins = 0;
  std::uint32_t offset_count = 0;
  float scale = 1;  // a power of two (fixed point)
  std::uint32_t pad0 = 0;
};
static_assert(sizeof(HistogramPush) == 48, "mirror of HistogramPush in push_constants.glsl");

// EXHAUSTIVE_PASS_* of push_constants.glsl.
enum ExhaustivePass : std::uint32_t { kPassEvidence = 0, kPassEntropy = 1 };

// The exhaustive expected-entropy passes.
struct ExhaustivePush {
  GridPush grid;
  std::uint32_t num_bins = 0;
  std::uint32_t pass = 0;  // ExhaustivePass
  std::uint32_t groups = 0;
  std::uint32_t offset = 0;
  std::uint32_t s_first = 0;
  std::uint32_t s_count = 0;
  std::uint32_t pad0 = 0;
  std::uint32_t pad1 = 0;
};
static_assert(sizeof(ExhaustivePush) == 64, "mirror of ExhaustivePush in push_constants.glsl");

// Row sums of partials kept in the scratch buffer.
struct RowsPush {
  std::uint32_t count = 0;
  std::uint32_t in_offset = 0;
  std::uint32_t out_offset = 0;
  std::uint32_t pad0 = 0;
};
static_assert(sizeof(RowsPush) == 16, "mirror of RowsPush in push_constants.glsl");

// REDUCE_MODE_* of push_constants.glsl.
enum ReduceMode : std::uint32_t { kReduceNormalize = 0, kReduceBeams = 1, kReduceEntropy = 2 };

// The result buffer (binding 6) as the reductions leave it.
struct ResultBlock {
  double total = 0;
  double entropy = 0;
  float factor = 1;
  float max_value = 0;
  std::uint32_t pad0 = 0;
  std::uint32_t pad1 = 0;
};
static_assert(sizeof(ResultBlock) == 32, "mirror of the result block in common.glsl");

// The largest push-constant struct (the size of the pipeline layout's range).
inline constexpr std::uint32_t kMaxPushBytes = 64;

}  // namespace amloc::vulkan

#endif  // AMLOC_ENGINE_VULKAN_PUSH_CONSTANTS_H_
