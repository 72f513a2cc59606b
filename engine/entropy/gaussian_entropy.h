// The paper's §3.4 expected entropy, with what it can be checked against at no
// more cost than its own: the mixture is sampled on a few cells near its modes
// (gaussian_mixture.h), and on those same cells the belief's own values give a
// second estimate. Where the mixture's cells hold little of the belief's mass,
// or its Gaussian shape disagrees with the belief there, the approximation
// cannot be trusted and the scheduler (entropy_scheduler.h) falls back to exact.
#ifndef AMLOC_ENGINE_ENTROPY_GAUSSIAN_ENTROPY_H_
#define AMLOC_ENGINE_ENTROPY_GAUSSIAN_ENTROPY_H_

#include <string>
#include <vector>

#include "engine/entropy/gaussian_mixture.h"
#include "engine/filter/markov_filter.h"
#include "engine/map/grid_map.h"

namespace amloc {

// When the §3.4 estimate is taken as it is.
struct GaussianTrust {
  double min_coverage = 0.98;   // the mixture's cells hold at least this share of the mass
  double max_shape_gap = 0.03;  // nats: mixture vs belief on those cells, every sensor
};

struct GaussianEstimate {
  std::vector<double> expected_entropy;  // E_k[H] by the mixture, per asked sensor
  double coverage = 0;   // Σ Bel over the mixture's (free, distinct) cells / Σ Bel
  double shape_gap = 0;  // max over sensors |E_k[H] by the mixture − by Bel on its cells|
  int cells = 0;         // distinct free cells sampled

  // Returns why the estimate is not to be trusted under `trust`; empty when it is.
  std::string Distrust(const GaussianTrust& trust) const;
};

// Returns the §3.4 estimate of E_k[H] = H − I_k for `sensors` from `belief`
// (total mass `mass`, entropy `prior_entropy` once normalised).
GaussianEstimate GaussianExpectedEntropies(const Belief& belief, double mass,
                                           const GridMap& grid_map, const SensorModel& model,
                                           const std::vector<int>& sensors, double prior_entropy,
                                           const MixtureParams& params);

}  // namespace amloc

#endif  // AMLOC_ENGINE_ENTROPY_GAUSSIAN_ENTROPY_H_
