#version 450
#extension GL_GOOGLE_include_directive : require
// Expected-range histogram, pass 1 (the input of the exact expected entropy).
// Workgroup (o, it) scans all of slice it: for each bin d it sums Bel over the cells
// whose bin in the range table (binding 2) at slice (it + params[o]) mod ntheta is d,
// and writes the slice's histogram to dst[((o·ntheta + it)·num_bins + d)·2 …+1].
//
// Sums are 64-bit fixed point: v = Bel·scale (scale = 2^k, so v is exact in float
// and Σ v < 2^62) split into a low and a high 32-bit word, added with 32-bit shared
// atomics that carry into the high word. Integer addition is exact and commutative,
// so the histogram does not depend on the order the device runs the threads in.
#define AMLOC_DST_TYPE uint
#include "common.glsl"

layout(constant_id = 3) const uint MAX_BINS = 64;  // ≥ num_bins

layout(push_constant) uniform PushBlock { HistogramPush p; };

shared uint hist[2 * MAX_BINS];  // bin d: [2d] low word, [2d + 1] high word

void main() {
  const uint o = gl_WorkGroupID.x, it = gl_WorkGroupID.y, t = gl_LocalInvocationID.x;
  const GridPush g = p.grid;
  const uint bins = p.num_bins;
  for (uint i = t; i < 2u * bins; i += WG) hist[i] = 0u;
  barrier();
  const uint shifted = it + params[o];  // < 2·ntheta: offsets are in [0, ntheta)
  const uint slice = shifted >= g.ntheta ? shifted - g.ntheta : shifted;
  Cursor c;
  c.e = t;
  c.iy = t / g.row_stride;
  c.ix = t - c.iy * g.row_stride;
  for (; c.e < g.slice_stride; NextCell(g, c)) {
    if (c.ix >= g.nx) continue;
    const float bel = src[it * g.slice_stride + c.e];
    if (!(bel > 0.0)) continue;
    const uint cell = slice * g.slice_stride + c.e;
    const uint bin = min(BIN_BYTES == 1u ? ByteAt(cell) : HalfAt(cell), bins - 1u);
    const float v = bel * p.scale;                         // exact: a power of two
    const float high = trunc(v * 2.3283064365386963e-10);  // ⌊v / 2^32⌋, exact
    const uint lo = uint(v - high * 4294967296.0);         // the remainder, exact
    const uint hi = uint(high);
    const uint old = atomicAdd(hist[2u * bin], lo);
    const uint carry = old + lo < old ? 1u : 0u;
    if (hi + carry != 0u) atomicAdd(hist[2u * bin + 1u], hi + carry);
  }
  barrier();
  const uint base = (o * g.ntheta + it) * 2u * bins;
  for (uint i = t; i < 2u * bins; i += WG) dst[base + i] = hist[i];
}
