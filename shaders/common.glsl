// Bindings, specialization constants and the tiling shared by the filter shaders.
//
// Every pass uses one descriptor-set layout (engine/vulkan/pipelines.h):
//   0 src      float[]  the input grid
//   1 dst      float[]  the output grid (may be the same buffer as src)
//   2 bytes    uint[]   packed uint8/uint16 data: the free mask or a range table
//   3 params   uint[]   motion plan or beam descriptors + log-likelihood rows
//   4 partials         per-workgroup partial sums (double, or float without f64)
//   5 maxima   float[]  per-workgroup partial maxima
//   6 result           totals and factors of the last reduction
//
// Tiling: workgroup (gx, it) covers elements [gx·CHUNK, (gx+1)·CHUNK) of slice it,
// CHUNK = WG·ITEMS; thread t visits gx·CHUNK + k·WG + t for k = 0 … ITEMS−1 in order,
// so every sum has one fixed order whatever the device schedules.
#ifndef AMLOC_SHADERS_COMMON_GLSL_
#define AMLOC_SHADERS_COMMON_GLSL_


#ifndef AMLOC_FLOAT64
#define AMLOC_FLOAT64 0
#endif
#if AMLOC_FLOAT64
#extension GL_EXT_shader_explicit_arithmetic_types_float64 : require
#endif

#include "push_constants.glsl"

layout(local_size_x_id = 0) in;
layout(constant_id = 1) const uint ITEMS = 4;
layout(constant_id = 2) const uint BIN_BYTES = 1;  // 1: uint8 range bins, 2: uint16

#define WG (gl_WorkGroupSize.x)

#if AMLOC_FLOAT64
#define PARTIAL double
#else
#define PARTIAL float
#endif
layout(std430, set = 0, binding = 0) readonly buffer SrcBuffer { float src[]; };
// A shader may view dst as other words (e.g. uint or PARTIAL partials kept in the
// scratch grid) by defining AMLOC_DST_TYPE before including this file.
#ifndef AMLOC_DST_TYPE
#define AMLOC_DST_TYPE float
#endif
layout(std430, set = 0, binding = 1) buffer DstBuffer { AMLOC_DST_TYPE dst[]; };
layout(std430, set = 0, binding = 2) readonly buffer BytesBuffer { uint bytes[]; };
layout(std430, set = 0, binding = 3) readonly buffer ParamsBuffer { uint params[]; };
layout(std430, set = 0, binding = 4) buffer PartialsBuffer { PARTIAL partials[]; };
layout(std430, set = 0, binding = 5) buffer MaximaBuffer { float maxima[]; };
layout(std430, set = 0, binding = 6) buffer ResultBuffer {
#if AMLOC_FLOAT64
  double total;
  double entropy;
#else
  uvec2 total_bits;
  uvec2 entropy_bits;
#endif
  float factor;
  float max_value;
  uint pad0;
  uint pad1;
} result;

#define NEG_INF uintBitsToFloat(0xff800000u)
// kernels::kFlushToZero: products below are stored as exact zeros.
const float FLUSH_TO_ZERO = 1e-30;

// Returns the element of the slice visited at step k by this thread.
uint SliceElement(const GridPush g, uint k) {
  return gl_WorkGroupID.x * (WG * ITEMS) + k * WG + gl_LocalInvocationID.x;
}

// The element of the slice a thread visits and its row and column. Integer
// division is slow (scalarised on CPU implementations), so a thread divides once
// and then steps by WG elements = step_rows rows + step_cols columns.
struct Cursor {
  uint e;
  uint iy;
  uint ix;
};

// Returns the cursor at this thread's first element (step k = 0).
Cursor FirstCell(const GridPush g) {
  Cursor c;
  c.e = SliceElement(g, 0u);
  c.iy = c.e / g.row_stride;
  c.ix = c.e - c.iy * g.row_stride;
  return c;
}

// Advances the cursor to the thread's next element (step k + 1).
void NextCell(const GridPush g, inout Cursor c) {
  c.e += WG;
  c.iy += g.step_rows;
  c.ix += g.step_cols;
  if (c.ix >= g.row_stride) {
    c.ix -= g.row_stride;
    c.iy += 1u;
  }
}

// Returns the index of this workgroup's partial.
uint PartialIndex(const GridPush g) { return gl_WorkGroupID.y * g.groups_x + gl_WorkGroupID.x; }

// Returns byte `i` of the packed byte array (mask or uint8 table).
uint ByteAt(uint i) { return (bytes[i >> 2] >> ((i & 3u) * 8u)) & 0xffu; }
// Returns 16-bit element `i` of the packed array (uint16 table).
uint HalfAt(uint i) { return (bytes[i >> 1] >> ((i & 1u) * 16u)) & 0xffffu; }

#endif  // AMLOC_SHADERS_COMMON_GLSL_
