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

// Scaling pass, and the sensor update's last pass (beam_apply.comp: factor only)
// (mirrors amloc::vulkan::ScalePush).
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

// Expected-range histogram passes (mirrors amloc::vulkan::HistogramPush).
struct HistogramPush {
  GridPush grid;
  uint num_bins;      // |D|
  uint offset_count;  // offsets in params[0 … offset_count)
  float scale;        // 2^k: Bel·scale is the fixed-point value, Σ Bel·scale < 2^62
  uint pad0;
};

// Exhaustive expected entropy passes (mirrors amloc::vulkan::ExhaustivePush).
struct ExhaustivePush {
  GridPush grid;
  uint num_bins;  // |S| = |D|
  uint pass;      // EXHAUSTIVE_PASS_*
  uint groups;    // G: workgroups of a grid pass (partials per reading)
  uint offset;    // the sensor's slice offset, in [0, ntheta)
  uint s_first;   // this dispatch's readings: [s_first, s_first + s_count)
  uint s_count;
  uint pad0;
  uint pad1;
};

const uint EXHAUSTIVE_PASS_EVIDENCE = 0u;  // partials of p(s)
const uint EXHAUSTIVE_PASS_ENTROPY = 1u;   // partials of H(Bel_s)

// Row sums of partials kept in dst (mirrors amloc::vulkan::RowsPush).
struct RowsPush {
  uint count;       // partials per row
  uint in_offset;   // row r's partials are dst[in_offset + r·count …]
  uint out_offset;  // its sum goes to dst[out_offset + r]
  uint pad0;
};

const uint REDUCE_MODE_NORMALIZE = 0u;  // total and factor = 1/total (1 when total ≤ 0)
const uint REDUCE_MODE_BEAMS = 1u;      // as NORMALIZE, but factor = 1 when max is not finite
const uint REDUCE_MODE_ENTROPY = 2u;    // entropy = Σ partials

#endif  // AMLOC_SHADERS_PUSH_CONSTANTS_GLSL_
