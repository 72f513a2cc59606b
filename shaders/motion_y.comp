#version 450
#extension GL_GOOGLE_include_directive : require
// Motion update, pass 1: dst[it][iy][ix] = Σ_j w_j · src[it][iy − (first + j)][ix]
// with slice it's y kernel; rows outside the grid contribute nothing, padding is 0.
#include "common.glsl"
#include "motion_plan.glsl"

layout(push_constant) uniform PushBlock { GridPush g; };

void main() {
  const uint it = gl_WorkGroupID.y;
  const int first = KernelFirst(it);
  const uint taps = KernelTaps(it);
  Cursor c = FirstCell(g);
  for (uint k = 0; k < ITEMS; ++k, NextCell(g, c)) {
    const uint e = c.e, iy = c.iy, ix = c.ix;
    if (e >= g.slice_stride) return;
    float value = 0.0;
    if (ix < g.nx) {
      for (uint j = 0; j < taps; ++j) {
        const int sy = int(iy) - first - int(j);
        if (sy < 0 || sy >= int(g.ny)) continue;
        value += KernelWeight(it, j) * src[it * g.slice_stride + uint(sy) * g.row_stride + ix];
      }
    }
    dst[it * g.slice_stride + e] = value;
  }
}
