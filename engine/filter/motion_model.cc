#include "engine/filter/motion_model.h"

#include <algorithm>
#include <cmath>

namespace amloc {

OdometryIncrement IncrementBetween(const Pose2& from, const Pose2& to) {
  OdometryIncrement inc;
  const double dx = to.x - from.x, dy = to.y - from.y;
  inc.trans = std::hypot(dx, dy);
  // Below a millimetre the direction of travel is noise: treat it as a turn in place.
  inc.rot1 = inc.trans > 1e-3 ? WrapAngle(std::atan2(dy, dx) - from.theta) : 0.0;
  inc.rot2 = WrapAngle(to.theta - from.theta - inc.rot1);
  return inc;
}

ShiftKernel MakeShiftKernel(double shift, double sigma) {
  // A shift within rounding of a whole cell (cos π · 1.4 / 0.1 = −14.000000000000002)
  // is that whole cell, not a 1e-15 tap on the neighbour.
  const double nearest = std::round(shift);
  if (std::fabs(shift - nearest) < 1e-9) shift = nearest;
  const int base = static_cast<int>(std::floor(shift));
  const double frac = shift - base;
  std::vector<double> gauss{1.0};
  int radius = 0;
  if (sigma > 1e-6) {
    radius = static_cast<int>(std::ceil(3 * sigma));
    gauss.assign(2 * radius + 1, 0.0);
    double sum = 0;
    for (int i = -radius; i <= radius; ++i) {
      gauss[i + radius] = std::exp(-0.5 * (i / sigma) * (i / sigma));
      sum += gauss[i + radius];
    }
    for (double& g : gauss) g /= sum;
  }
  // Convolve the bilinear pair {1 − frac at base, frac at base + 1} with the Gaussian.
  std::vector<double> combined(gauss.size() + 1, 0.0);
  for (std::size_t i = 0; i < gauss.size(); ++i) {
    combined[i] += (1 - frac) * gauss[i];
    combined[i + 1] += frac * gauss[i];
  }
  ShiftKernel kernel;
  kernel.first = base - radius;
  // Drop exact zeros at the ends (an integer shift) so the kernel stays short.
  std::size_t lo = 0, hi = combined.size();
  while (lo + 1 < hi && combined[lo] == 0.0) ++lo;
  while (hi > lo + 1 && combined[hi - 1] == 0.0) --hi;
  kernel.first += static_cast<int>(lo);
  for (std::size_t i = lo; i < hi; ++i) kernel.weights.push_back(static_cast<float>(combined[i]));
  return kernel;
}

MotionPlan PlanMotion(const OdometryIncrement& inc, const OdometryNoise& noise,
                      const GridGeometry& geometry) {
  MotionPlan plan;
  const double turned = std::fabs(inc.rot1) + std::fabs(inc.rot2);
  if (inc.trans == 0 && turned == 0) {
    plan.identity = true;
    return plan;
  }
  const double sigma_rot1 =
      noise.rot_per_rot * std::fabs(inc.rot1) + noise.rot_per_trans * inc.trans;
  const double sigma_rot2 =
      noise.rot_per_rot * std::fabs(inc.rot2) + noise.rot_per_trans * inc.trans;
  const double sigma_trans = noise.trans_per_trans * inc.trans + noise.trans_per_rot * turned;
  // Isotropic stand-in for the along-track (σ_trans) and cross-track (trans·σ_rot1)
  // spread: the same total variance shared by both axes.
  const double sigma_xy =
      std::max(noise.min_xy_sigma,
               std::sqrt(0.5 * (sigma_trans * sigma_trans + std::pow(inc.trans * sigma_rot1, 2))));
  const double sigma_theta = std::max(noise.min_theta_sigma, std::hypot(sigma_rot1, sigma_rot2));
  const double sigma_cells = sigma_xy / geometry.xy_res();
  const int n = geometry.ntheta();
  plan.x_kernels.resize(n);
  plan.y_kernels.resize(n);
  for (int it = 0; it < n; ++it) {
    const double heading = geometry.BinTheta(it) + inc.rot1;
    plan.x_kernels[it] =
        MakeShiftKernel(inc.trans * std::cos(heading) / geometry.xy_res(), sigma_cells);
    plan.y_kernels[it] =
        MakeShiftKernel(inc.trans * std::sin(heading) / geometry.xy_res(), sigma_cells);
  }
  plan.theta = MakeShiftKernel((inc.rot1 + inc.rot2) / geometry.theta_res(),
                               sigma_theta / geometry.theta_res());
  return plan;
}

}  // namespace amloc
