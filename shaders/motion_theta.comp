#version 450
#extension GL_GOOGLE_include_directive : require
// Motion update, pass 3: dst[it][e] = Σ_j w_j · src[(it − (first + j)) mod ntheta][e],
// zero where the free mask (binding 2, [y][x] bytes) is 0 and in the padding; writes
// each output slice's workgroup partial sum. Workgroup row gy mixes the eight output
// slices 8·gy … 8·gy + 7 (those below ntheta) from one window of taps + 7 source
// values per cell, each read once (as the CPU backend's sliding mix).
#include "common.glsl"
#include "motion_plan.glsl"
#include "reduce.glsl"

layout(push_constant) uniform PushBlock { GridPush g; };

const uint OUTPUTS = 8u;  // engine/vulkan/vulkan_backend.cc: kThetaOutputs

void main() {
  const uint first_out = gl_WorkGroupID.y * OUTPUTS;
  const uint h = 2u * g.ntheta;
  const int first = KernelFirst(h);
  const uint taps = KernelTaps(h);
  const int n = int(g.ntheta);
  // Window index m feeds output o (0 … OUTPUTS − 1) as tap j = o + taps − 1 − m; it
  // is source slice first_out − first − (taps − 1) + m (mod n). The walk starts at
  // the top, m = taps + OUTPUTS − 2, so every output adds its taps in order j = 0, 1, …
  const uint top = uint(((int(first_out) - first + int(OUTPUTS) - 1) % n + n) % n);
  PARTIAL sums[OUTPUTS];
  for (uint o = 0; o < OUTPUTS; ++o) sums[o] = PARTIAL(0);
  Cursor c = FirstCell(g);
  for (uint k = 0; k < ITEMS; ++k, NextCell(g, c)) {
    const uint e = c.e;
    if (e >= g.slice_stride) break;
    float values[OUTPUTS];
    for (uint o = 0; o < OUTPUTS; ++o) values[o] = 0.0;
    if (c.ix < g.nx && ByteAt(e) != 0u) {
      uint s = top;
      for (uint step = 0; step < taps + OUTPUTS - 1u; ++step) {
        const int m = int(taps + OUTPUTS) - 2 - int(step);
        const float v = src[s * g.slice_stride + e];
        for (uint o = 0; o < OUTPUTS; ++o) {
          const int j = int(o) + int(taps) - 1 - m;
          if (j >= 0 && j < int(taps)) values[o] += KernelWeight(h, uint(j)) * v;
        }
        s = s == 0u ? g.ntheta - 1u : s - 1u;
      }
    }
    for (uint o = 0; o < OUTPUTS; ++o) {
      if (first_out + o < g.ntheta) {
        dst[(first_out + o) * g.slice_stride + e] = values[o];
        sums[o] += PARTIAL(values[o]);
      }
    }
  }
  for (uint o = 0; o < OUTPUTS; ++o) {
    const PARTIAL total = WorkgroupSum(sums[o]);
    if (gl_LocalInvocationID.x == 0 && first_out + o < g.ntheta) {
      partials[(first_out + o) * g.groups_x + gl_WorkGroupID.x] = total;
    }
    barrier();  // thread 0 reads the shared total before the next sum overwrites it
  }
}
