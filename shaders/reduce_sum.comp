#version 450
#extension GL_GOOGLE_include_directive : require
// One workgroup, double precision only: sums partials[0 … count) in a fixed order
// (thread t takes t, t + WG, … in turn, then the tree) and stores, by mode, the total
// and the normalization factor float(1/total), or the entropy.
#include "common.glsl"
#include "reduce.glsl"

layout(push_constant) uniform PushBlock { ReducePush r; };

void main() {
  PARTIAL sum = PARTIAL(0);
  for (uint i = gl_LocalInvocationID.x; i < r.count; i += WG) sum += partials[i];
  const PARTIAL total = WorkgroupSum(sum);
  if (gl_LocalInvocationID.x != 0) return;
  if (r.mode == REDUCE_MODE_ENTROPY) {
    result.entropy = total;
    return;
  }
  result.total = total;
  float factor = total > PARTIAL(0) ? float(PARTIAL(1) / total) : 1.0;
  if (r.mode == REDUCE_MODE_BEAMS && (isinf(result.max_value) || isnan(result.max_value))) {
    factor = 1.0;
  }
  result.factor = factor;
}
