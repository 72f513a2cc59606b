#version 450
#extension GL_GOOGLE_include_directive : require
// Motion update, pass 3: dst[it][e] = Σ_j w_j · src[(it − (first + j)) mod ntheta][e],
// zero where the free mask (binding 2, [y][x] bytes) is 0 and in the padding; writes
// the workgroup's partial sum of dst.
#include "common.glsl"
#include "motion_plan.glsl"
#include "reduce.glsl"

layout(push_constant) uniform PushBlock { GridPush g; };

void main() {
  const uint it = gl_WorkGroupID.y;
  const uint h = 2u * g.ntheta;
  const int first = KernelFirst(h);
  const uint taps = KernelTaps(h);
  const int n = int(g.ntheta);
  // Source slice of tap 0, (it − first) mod n, once per workgroup; tap j's is one less.
  const uint s0 = uint(((int(it) - first) % n + n) % n);
  PARTIAL sum = PARTIAL(0);
  Cursor c = FirstCell(g);
  for (uint k = 0; k < ITEMS; ++k, NextCell(g, c)) {
    const uint e = c.e;
    if (e >= g.slice_stride) break;
    float value = 0.0;
    if (c.ix < g.nx && ByteAt(e) != 0u) {
      uint s = s0;
      for (uint j = 0; j < taps; ++j) {
        value += KernelWeight(h, j) * src[s * g.slice_stride + e];
        s = s == 0u ? g.ntheta - 1u : s - 1u;
      }
    }
    dst[it * g.slice_stride + e] = value;
    sum += PARTIAL(value);
  }
  const PARTIAL total = WorkgroupSum(sum);
  if (gl_LocalInvocationID.x == 0) partials[PartialIndex(g)] = total;
}
