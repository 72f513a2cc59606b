#version 450
#extension GL_GOOGLE_include_directive : require
// Normalization, pass 1: the workgroup's partial sum of src.
#include "common.glsl"
#include "reduce.glsl"

layout(push_constant) uniform PushBlock { GridPush g; };

void main() {
  const uint it = gl_WorkGroupID.y;
  PARTIAL sum = PARTIAL(0);
  for (uint k = 0; k < ITEMS; ++k) {
    const uint e = SliceElement(g, k);
    if (e >= g.slice_stride) break;
    sum += PARTIAL(src[it * g.slice_stride + e]);
  }
  const PARTIAL total = WorkgroupSum(sum);
  if (gl_LocalInvocationID.x == 0) partials[PartialIndex(g)] = total;
}
