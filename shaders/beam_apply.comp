#version 450
#extension GL_GOOGLE_include_directive : require
// Sensor update, pass 2: dst (Bel) = (Bel · factor) · exp(min(src (ll) − result.max_value,
// 0)), products below kFlushToZero become 0; writes the workgroup's partial sum of dst.
// The factor is a motion's pending renormalisation (1 if none). The clamp, as in the
// CPU's MultiplyByExp, keeps a cell without mass whose ll exceeds the maximum (taken
// where Bel > 0) at 0 instead of 0 · inf = NaN. When max_value is not finite (no cell
// with Bel > 0 has a finite likelihood) Bel is only scaled by the factor.
#include "common.glsl"
#include "reduce.glsl"

layout(push_constant) uniform PushBlock { ScalePush p; };

void main() {
  const uint it = gl_WorkGroupID.y;
  const float offset = result.max_value;
  const bool apply = !isinf(offset) && !isnan(offset);
  PARTIAL sum = PARTIAL(0);
  for (uint k = 0; k < ITEMS; ++k) {
    const uint e = SliceElement(p.grid, k);
    if (e >= p.grid.slice_stride) break;
    const uint at = it * p.grid.slice_stride + e;
    float bel = dst[at] * p.factor;
    if (apply) {
      bel *= exp(min(src[at] - offset, 0.0));
      if (bel < FLUSH_TO_ZERO) bel = 0.0;
    }
    dst[at] = bel;
    sum += PARTIAL(bel);
  }
  const PARTIAL total = WorkgroupSum(sum);
  if (gl_LocalInvocationID.x == 0) partials[PartialIndex(p.grid)] = total;
}
