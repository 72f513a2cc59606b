#version 450
#extension GL_GOOGLE_include_directive : require
// Entropy, pass 1: the workgroup's partial of Σ −p·ln p over src = p > 0 (float
// logarithm, product and sum in PARTIAL precision).
#include "common.glsl"
#include "reduce.glsl"

layout(push_constant) uniform PushBlock { GridPush g; };

void main() {
  const uint it = gl_WorkGroupID.y;
  PARTIAL sum = PARTIAL(0);
  for (uint k = 0; k < ITEMS; ++k) {
    const uint e = SliceElement(g, k);
    if (e >= g.slice_stride) break;
    const float p = src[it * g.slice_stride + e];
    if (p > 0.0) sum -= PARTIAL(p) * PARTIAL(log(p));
  }
  const PARTIAL total = WorkgroupSum(sum);
  if (gl_LocalInvocationID.x == 0) partials[PartialIndex(g)] = total;
}
