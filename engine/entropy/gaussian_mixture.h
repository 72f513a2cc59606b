// The paper's §3.4 approximation: the belief as a small mixture of Gaussians
// fitted around its local maxima above a threshold, and that mixture sampled on
// the few cells near each component, where expected ranges can be looked up.
#ifndef AMLOC_ENGINE_ENTROPY_GAUSSIAN_MIXTURE_H_
#define AMLOC_ENGINE_ENTROPY_GAUSSIAN_MIXTURE_H_

#include <Eigen/Core>
#include <vector>

#include "engine/common/pose.h"
#include "engine/grid/belief.h"

namespace amloc {

struct MixtureParams {
  double threshold = 0.1;  // local maxima count when Bel ≥ threshold · max Bel
  int components = 6;      // at most this many Gaussians (m)
  // Maxima closer than this to a stronger one belong to its component.
  double merge_radius_xy = 0.5;
  double merge_radius_theta = DegreesToRadians(15.0);
  double sample_sigmas = 3.0;  // cells within ±sample_sigmas σ per axis are sampled
  int max_half_width = 10;     // at most this many cells (bins) each side of the mean
};

struct GaussianComponent {
  double weight = 0;           // share of the mixture (they sum to 1)
  Eigen::Vector3d mean;        // x, y (grid frame, metres), θ (radians)
  Eigen::Matrix3d covariance;  // plus (a quarter cell)² and (a quarter bin)² on the diagonal
};

// One grid cell of the sampled mixture and its probability.
struct WeightedCell {
  int it = 0, iy = 0, ix = 0;
  double weight = 0;
};

// Returns up to params.components Gaussians fitted (weighted mean and covariance,
// angles on the circle) to the belief around its strongest separated maxima;
// empty when the belief is all zero.
std::vector<GaussianComponent> FitGaussianMixture(const Belief& belief,
                                                  const MixtureParams& params);

// Returns the mixture discretised on the grid: per component, the cells within
// ±sample_sigmas standard deviations of its mean (per axis, at most
// max_half_width each side), weighted by the Gaussian density at the cell centre
// and scaled to the component's weight; weights sum to 1.
std::vector<WeightedCell> SampleMixture(const std::vector<GaussianComponent>& mixture,
                                        const GridGeometry& geometry, const MixtureParams& params);

}  // namespace amloc

#endif  // AMLOC_ENGINE_ENTROPY_GAUSSIAN_MIXTURE_H_
