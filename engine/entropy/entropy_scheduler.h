// The scheduling layer for expected entropies: runs the requested method for every
// asked sensor on the backend that holds the belief (its own fast path where it
// Supports() the operation, the host default otherwise), times it, and with
// `validate` runs `exhaustive` beside it on the same belief and reports how far
// the chosen method deviates. The §3.4 Gaussian method checks itself on its own
// cells (gaussian_entropy.h) and falls back to exact where it cannot be trusted.
#ifndef AMLOC_ENGINE_ENTROPY_ENTROPY_SCHEDULER_H_
#define AMLOC_ENGINE_ENTROPY_ENTROPY_SCHEDULER_H_

#include <optional>
#include <string>
#include <vector>

#include "engine/backend/filter_backend.h"
#include "engine/entropy/expected_entropy.h"
#include "engine/entropy/gaussian_entropy.h"
#include "engine/entropy/gaussian_mixture.h"
#include "engine/filter/belief_filter.h"
#include "engine/filter/markov_filter.h"

namespace amloc {

struct EntropyRequest {
  EntropyMethod method = EntropyMethod::kExact;
  bool validate = false;
  MixtureParams mixture;
  std::vector<int> sensors;  // empty = every sensor of the rig
  // gaussian: where the estimate is not trusted, give the exact method's instead.
  bool gaussian_fallback = true;
  GaussianTrust trust;
};

// How the chosen method compares with `exhaustive` on the same belief.
struct EntropyValidation {
  std::vector<double> exhaustive;  // per asked sensor
  double max_abs_deviation = 0;    // nats
  double max_rel_deviation = 0;    // relative to the exhaustive value
  int exhaustive_best = -1;
  bool best_agrees = false;
  double exhaustive_ms = 0;
};

struct EntropyReport {
  EntropyMethod method = EntropyMethod::kExact;
  std::string ran_on;  // which backend computed the sums
  double prior_entropy = 0;
  std::vector<int> sensors;
  std::vector<double> expected_entropy;  // E_k[H] per sensor in `sensors`
  int best = -1;                         // the sensor with the lowest E_k[H]
  double time_ms = 0;
  std::optional<GaussianEstimate> gaussian;  // gaussian: the mixture's estimate and its check
  std::string fallback;  // why gaussian fell back to exact (expected_entropy is exact's); "" if not
  std::optional<EntropyValidation> validation;
};

// Returns the expected entropy of reading each asked sensor once, from the belief
// held by `backend`, with the tables and likelihoods of `model` over `grid_map`.
EntropyReport ComputeExpectedEntropies(ComputeBackend& backend, const GridMap& grid_map,
                                       const SensorModel& model, const EntropyRequest& request);

// Returns I_k, the information reading each of `sensors` once gives about the
// pose, on any representation of the belief: from its range histograms
// (BeliefFilter::RangeHistogram) and `likelihood`. E_k[H] = H(Bel) − I_k.
std::vector<double> InformationByHistograms(BeliefFilter& filter, const LikelihoodTable& likelihood,
                                            const std::vector<int>& sensors);

// Returns the expected entropy of reading each of `sensors` once by the exact
// method on any representation of the belief (InformationByHistograms); no validation.
EntropyReport ComputeExpectedEntropiesByHistograms(BeliefFilter& filter,
                                                   const LikelihoodTable& likelihood,
                                                   const std::vector<int>& sensors);

// Returns how `report` deviates from `exhaustive` (the exhaustive E_k[H] of each
// of its sensors), which took `exhaustive_ms` to compute.
EntropyValidation CompareWithExhaustive(const EntropyReport& report,
                                        const std::vector<double>& exhaustive,
                                        double exhaustive_ms);

}  // namespace amloc

#endif  // AMLOC_ENGINE_ENTROPY_ENTROPY_SCHEDULER_H_
