#version 450
#extension GL_GOOGLE_include_directive : require
// Exhaustive expected entropy E[H] = Σ_s p(s)·H(Bel_s) (eq. 6), the literal double sum
// over readings s and cells l, in two grid passes per sensor:
//   EVIDENCE: partials of p(s) = Σ_l P(s | d_l)·Bel(l)/T,
//   ENTROPY:  partials of H(Bel_s) = −Σ_l q·ln q, q = P(s | d_l)·Bel(l)/T/p(s),
// with d_l the bin of the table (binding 2) at slice (it + offset) mod ntheta.
// params: T (the belief's total) then P(s | d) at [s·num_bins + d], as PARTIAL words.
// A dispatch covers readings [s_first, s_first + s_count). dst (PARTIAL[]), S =
// num_bins, G = groups: p(s) at [s], H(Bel_s) at [S + s], and this dispatch's
// partials at [2S + (s − s_first)·G + group] (reduce_rows.comp sums them).
//
// Workgroup (gx, it) caches its chunk's Bel and bins in shared memory; thread t then
// sums readings s = t, t + WG, … over the chunk's cells in index order, so every
// partial has one fixed order.
#define AMLOC_DST_TYPE PARTIAL
#include "common.glsl"
#include "log_double.glsl"

layout(push_constant) uniform PushBlock { ExhaustivePush p; };

shared float chunk_bel[WG * ITEMS];
shared uint chunk_bin[WG * ITEMS];

#if AMLOC_FLOAT64
PARTIAL ParamAt(uint i) { return packDouble2x32(uvec2(params[2u * i], params[2u * i + 1u])); }
#else
PARTIAL ParamAt(uint i) { return uintBitsToFloat(params[i]); }
#endif

void main() {
  const GridPush g = p.grid;
  const uint it = gl_WorkGroupID.y, t = gl_LocalInvocationID.x, bins = p.num_bins;
  const uint shifted = it + p.offset;
  const uint slice = shifted >= g.ntheta ? shifted - g.ntheta : shifted;
  Cursor c = FirstCell(g);
  for (uint k = 0; k < ITEMS; ++k, NextCell(g, c)) {
    float bel = 0.0;
    uint bin = 0u;
    if (c.e < g.slice_stride && c.ix < g.nx) {
      bel = src[it * g.slice_stride + c.e];
      const uint cell = slice * g.slice_stride + c.e;
      bin = min(BIN_BYTES == 1u ? ByteAt(cell) : HalfAt(cell), bins - 1u);
    }
    chunk_bel[k * WG + t] = bel;
    chunk_bin[k * WG + t] = bin;
  }
  barrier();
  const PARTIAL total = ParamAt(0u);
  const uint group = PartialIndex(g);
  const uint partial_at = 2u * bins + group;
  for (uint s = p.s_first + t; s < p.s_first + p.s_count; s += WG) {
    const uint out_at = partial_at + (s - p.s_first) * p.groups;
    PARTIAL sum = PARTIAL(0);
    if (p.pass == EXHAUSTIVE_PASS_EVIDENCE) {
      for (uint i = 0; i < WG * ITEMS; ++i) {
        const float bel = chunk_bel[i];
        if (bel > 0.0) sum += ParamAt(1u + s * bins + chunk_bin[i]) * PARTIAL(bel) / total;
      }
      dst[out_at] = sum;
    } else {
      const PARTIAL p_s = dst[s];
      if (p_s > PARTIAL(0)) {
        for (uint i = 0; i < WG * ITEMS; ++i) {
          const float bel = chunk_bel[i];
          if (!(bel > 0.0)) continue;
          const PARTIAL q = ParamAt(1u + s * bins + chunk_bin[i]) * PARTIAL(bel) / total / p_s;
          if (q > PARTIAL(0)) sum -= q * PARTIAL_LOG(q);
        }
      }
      dst[out_at] = sum;
    }
  }
}
