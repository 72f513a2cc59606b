#version 450
#extension GL_GOOGLE_include_directive : require
// Sensor update, pass 1 (one dispatch per run of beams sharing a range table, the
// table in binding 2): dst[i] (+)= Σ_beams ll_b[D_table[(it + o_b) mod ntheta][e]], in
// beam order; writes the workgroup's maximum of dst over cells with src (Bel) > 0.
// Beam b's descriptor is params[2b … 2b+1] = {slice offset o_b, word of its ll row}.
#include "common.glsl"
#include "reduce.glsl"

layout(push_constant) uniform PushBlock { BeamPush p; };

void main() {
  const uint it = gl_WorkGroupID.y;
  float best = NEG_INF;
  for (uint k = 0; k < ITEMS; ++k) {
    const uint e = SliceElement(p.grid, k);
    if (e >= p.grid.slice_stride) break;
    const uint at = it * p.grid.slice_stride + e;
    float acc = p.accumulate != 0u ? dst[at] : 0.0;
    for (uint b = p.first_beam; b < p.first_beam + p.beam_count; ++b) {
      const uint shifted = it + params[2u * b];  // < 2·ntheta: offsets are in [0, ntheta)
      const uint slice = shifted >= p.grid.ntheta ? shifted - p.grid.ntheta : shifted;
      const uint cell = slice * p.grid.slice_stride + e;
      const uint bin = min(BIN_BYTES == 1u ? ByteAt(cell) : HalfAt(cell), p.num_bins - 1u);
      acc += uintBitsToFloat(params[params[2u * b + 1u] + bin]);
    }
    dst[at] = acc;
    if (src[at] > 0.0) best = max(best, acc);
  }
  const float m = WorkgroupMax(best);
  if (gl_LocalInvocationID.x == 0) maxima[PartialIndex(p.grid)] = m;
}
