// The motion plan in the params buffer (written by engine/vulkan/vulkan_backend.cc):
// kernel h has the header params[4h … 4h+3] = {first (int), taps, weight word, 0};
// h = it: y kernel of slice it; h = ntheta + it: x kernel; h = 2·ntheta: θ kernel.
// Kernel semantics: out[i] = Σ_j w_j · in[i − (first + j)].
#ifndef AMLOC_SHADERS_MOTION_PLAN_GLSL_
#define AMLOC_SHADERS_MOTION_PLAN_GLSL_

int KernelFirst(uint h) { return int(params[4u * h]); }
uint KernelTaps(uint h) { return params[4u * h + 1u]; }
float KernelWeight(uint h, uint j) { return uintBitsToFloat(params[params[4u * h + 2u] + j]); }

#endif  // AMLOC_SHADERS_MOTION_PLAN_GLSL_
