#version 450
#extension GL_GOOGLE_include_directive : require
// One workgroup: result.max_value = max of maxima[0 … count) (−∞ when all are).
#include "common.glsl"
#include "reduce.glsl"

layout(push_constant) uniform PushBlock { ReducePush r; };

void main() {
  float best = NEG_INF;
  for (uint i = gl_LocalInvocationID.x; i < r.count; i += WG) best = max(best, maxima[i]);
  const float m = WorkgroupMax(best);
  if (gl_LocalInvocationID.x == 0) result.max_value = m;
}
