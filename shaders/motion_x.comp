#version 450
#extension GL_GOOGLE_include_directive : require
// Motion update, pass 2: dst[it][iy][ix] = Σ_j w_j · src[it][iy][ix − (first + j)]
// with slice it's x kernel; columns outside the grid contribute nothing, padding is 0.
#include "common.glsl"
#include "motion_plan.glsl"

layout(push_constant) uniform PushBlock { GridPush g; };

void main() {
  const uint it = gl_WorkGroupID.y;
  const uint h = g.ntheta + it;
  const int first = KernelFirst(h);
  const uint taps = KernelTaps(h);
  Cursor c = FirstCell(g);
  for (uint k = 0; k < ITEMS; ++k, NextCell(g, c)) {
    const uint e = c.e, iy = c.iy, ix = c.ix;
    if (e >= g.slice_stride) return;
    float value = 0.0;
    if (ix < g.nx) {
      const uint row = it * g.slice_stride + iy * g.row_stride;
      for (uint j = 0; j < taps; ++j) {
        const int sx = int(ix) - first - int(j);
        if (sx < 0 || sx >= int(g.nx)) continue;
        value += KernelWeight(h, j) * src[row + uint(sx)];
      }
    }
    dst[it * g.slice_stride + e] = value;
  }
}
