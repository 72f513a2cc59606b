// Workgroup tree reductions in shared memory (WG must be a power of two). The
// order of the additions is fixed by the thread numbering alone.
#ifndef AMLOC_SHADERS_REDUCE_GLSL_
#define AMLOC_SHADERS_REDUCE_GLSL_

shared PARTIAL reduce_sum_scratch[WG];
shared float reduce_max_scratch[WG];

// Returns, in thread 0, Σ value over the workgroup (other threads get garbage).
PARTIAL WorkgroupSum(PARTIAL value) {
  const uint t = gl_LocalInvocationID.x;
  reduce_sum_scratch[t] = value;
  barrier();
  for (uint s = WG / 2; s > 0; s >>= 1) {
    if (t < s) reduce_sum_scratch[t] += reduce_sum_scratch[t + s];
    barrier();
  }
  return reduce_sum_scratch[0];
}

// Returns, in every thread, the maximum of value over the workgroup.
float WorkgroupMax(float value) {
  const uint t = gl_LocalInvocationID.x;
  reduce_max_scratch[t] = value;
  barrier();
  for (uint s = WG / 2; s > 0; s >>= 1) {
    if (t < s) reduce_max_scratch[t] = max(reduce_max_scratch[t], reduce_max_scratch[t + s]);
    barrier();
  }
  return reduce_max_scratch[0];
}

#endif  // AMLOC_SHADERS_REDUCE_GLSL_
