// Push-constant structs of the filter shaders. Each mirrors, field for field, a
// struct of engine/vulkan/push_constants.h (whose static_asserts pin the sizes).
#ifndef AMLOC_SHADERS_PUSH_CONSTANTS_GLSL_
#define AMLOC_SHADERS_PUSH_CONSTANTS_GLSL_

// The belief's padded layout [θ][y][x] and the workgroup tiling of one θ slice
// (mirrors amloc::vulkan::GridPush).
struct GridPush {
  uint nx;
  uint ny;
  uint ntheta;
  uint row_stride;
  uint slice_stride;
  uint groups_x;   // workgroups per slice (dispatch x); dispatch y is the slice
  uint step_rows;  // WG / row_stride: rows a thread advances per step
  uint step_cols;  // WG % row_stride: columns it advances besides
};

// Sensor update, log-likelihood pass (mirrors amloc::vulkan::BeamPush).
struct BeamPush {
  GridPush grid;
  uint first_beam;  // beams [first_beam, first_beam + beam_count) of the params buffer
  uint beam_count;
  uint num_bins;    // |D|: entries of each beam's log-likelihood row
  uint accumulate;  // 0: start from 0; 1: add to the values already in dst
};

// Scaling pass (mirrors amloc::vulkan::ScalePush).
struct ScalePush {
  GridPush grid;
  float factor;     // used when use_result == 0
  uint use_result;  // 1: take the factor from the result buffer
  uint pad0;
  uint pad1;
};

// Final single-workgroup reductions (mirrors amloc::vulkan::ReducePush).
struct ReducePush {
  uint count;  // number of partials
  uint mode;   // REDUCE_MODE_*
  uint pad0;
  uint pad1;
};

const uint REDUCE_MODE_NORMALIZE = 0u;  // total and factor = 1/total (1 when total ≤ 0)
const uint REDUCE_MODE_BEAMS = 1u;      // as NORMALIZE, but factor = 1 when max is not finite
const uint REDUCE_MODE_ENTROPY = 2u;    // entropy = Σ partials

#endif  // AMLOC_SHADERS_PUSH_CONSTANTS_GLSL_
