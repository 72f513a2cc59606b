#version 450
#extension GL_GOOGLE_include_directive : require
// Workgroup r: dst[out_offset + r] = Σ dst[in_offset + r·count + i] over i < count in a
// fixed order (thread t takes t, t + WG, … in turn, then the tree); dst is PARTIAL[].
#define AMLOC_DST_TYPE PARTIAL
#include "common.glsl"
#include "reduce.glsl"

layout(push_constant) uniform PushBlock { RowsPush r; };

void main() {
  const uint row = gl_WorkGroupID.x;
  PARTIAL sum = PARTIAL(0);
  for (uint i = gl_LocalInvocationID.x; i < r.count; i += WG) sum += dst[r.in_offset + row * r.count + i];
  const PARTIAL total = WorkgroupSum(sum);
  if (gl_LocalInvocationID.x == 0) dst[r.out_offset + row] = total;
}
