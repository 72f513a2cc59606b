// The motion update as a backend runs it: per-slice shifts and blurs along x and
// y, then a gather along θ. The motion model (engine/filter/motion_model.h) makes
// the plan; every backend applies it.
#ifndef AMLOC_ENGINE_BACKEND_MOTION_PLAN_H_
#define AMLOC_ENGINE_BACKEND_MOTION_PLAN_H_

#include <vector>

namespace amloc {

// A 1-D discrete kernel: out[i] = Σ_j weights[j] · in[i − (first + j)].
struct ShiftKernel {
  int first = 0;
  std::vector<float> weights;
};

// The motion update of the whole grid as per-slice image operations:
// each source slice it is shifted and blurred by the separable kernels
// x_kernels[it] ⊗ y_kernels[it] (cells), then output slice it' gathers
// Σ_j theta.weights[j] · slice[it' − (theta.first + j)] (mod ntheta).
struct MotionPlan {
  std::vector<ShiftKernel> x_kernels;
  std::vector<ShiftKernel> y_kernels;
  ShiftKernel theta;
  bool identity = false;  // true when the robot did not move: nothing to do
};

}  // namespace amloc

#endif  // AMLOC_ENGINE_BACKEND_MOTION_PLAN_H_
