#version 450
#extension GL_GOOGLE_include_directive : require
// dst[i] = src[i] · factor, the factor from the push constants or from the result of
// the last reduction (src and dst may be one buffer).
#include "common.glsl"

layout(push_constant) uniform PushBlock { ScalePush p; };

void main() {
  const uint it = gl_WorkGroupID.y;
  const float factor = p.use_result != 0u ? result.factor : p.factor;
  for (uint k = 0; k < ITEMS; ++k) {
    const uint e = SliceElement(p.grid, k);
    if (e >= p.grid.slice_stride) return;
    const uint at = it * p.grid.slice_stride + e;
    dst[at] = src[at] * factor;
  }
}
