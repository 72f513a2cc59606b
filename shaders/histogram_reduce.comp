#version 450
#extension GL_GOOGLE_include_directive : require
// Expected-range histogram, pass 2: thread r = o·num_bins + d sums the ntheta slice
// histograms of range_histogram.comp for offset o and bin d in slice order, as 64-bit
// integers in two words, into dst[F + 2r …+1] with F = offset_count·ntheta·num_bins·2.
#define AMLOC_DST_TYPE uint
#include "common.glsl"

layout(push_constant) uniform PushBlock { HistogramPush p; };

void main() {
  const uint r = gl_WorkGroupID.x * WG + gl_LocalInvocationID.x;
  const uint bins = p.num_bins, n = p.grid.ntheta;
  if (r >= p.offset_count * bins) return;
  const uint o = r / bins, d = r - o * bins;
  uint lo = 0u, hi = 0u;
  for (uint it = 0u; it < n; ++it) {
    const uint at = ((o * n + it) * bins + d) * 2u;
    const uint sum = lo + dst[at];
    hi += dst[at + 1u] + (sum < lo ? 1u : 0u);
    lo = sum;
  }
  const uint out_at = p.offset_count * n * bins * 2u + 2u * r;
  dst[out_at] = lo;
  dst[out_at + 1u] = hi;
}
