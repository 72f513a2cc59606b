// The interfaces a compute backend implements. The belief lives inside the
// backend (on a GPU it stays resident on the device); callers send plans and
// readings and ask for small results. Each caller sees only the part it needs:
// the Markov filter a FilterBackend, expected entropy an EntropyBackend; a
// ComputeBackend is both, plus what the scheduling layer asks of it.
#ifndef AMLOC_ENGINE_BACKEND_FILTER_BACKEND_H_
#define AMLOC_ENGINE_BACKEND_FILTER_BACKEND_H_

#include <cstdint>
#include <string>
#include <vector>

#include "engine/backend/motion_plan.h"
#include "engine/grid/belief.h"
#include "engine/sensor/range_table.h"

namespace amloc {

// The likelihood of one beam's reading: the filter looks up, at each cell, the
// expected range bin of table `table` at slice (it + offset) mod ntheta, and
// multiplies Bel by exp(log_likelihood[bin]).
struct BeamLikelihood {
  int table = 0;
  int offset = 0;
  const float* log_likelihood = nullptr;  // |D| entries
};

// What a measurement or motion update did to the belief's total mass.
struct UpdateResult {
  // Σ Bel after the update and before renormalisation (for the sensor update, with
  // the likelihoods scaled by exp(−max log-likelihood)); for a normalised input
  // belief this is the share of mass kept. 0 means the belief died.
  double mass_kept = 1;
};

// What the Markov filter needs: the belief, its updates, and small reductions.
class FilterBackend {
 public:
  virtual ~FilterBackend() = default;

  // Replaces the belief (its geometry must be the backend's). `belief` may be
  // the one GetBelief returned, changed in place: the backend takes the change up.
  virtual void SetBelief(const Belief& belief) = 0;
  // Returns the current belief (copied back from the device where there is one).
  virtual const Belief& GetBelief() = 0;
  // Applies a motion plan: shift, blur, rotate, remove mass on non-free cells, renormalise.
  virtual UpdateResult ApplyMotion(const MotionPlan& plan) = 0;
  // Multiplies Bel by the product of the beams' likelihoods and renormalises.
  virtual UpdateResult ApplyBeams(const std::vector<BeamLikelihood>& beams) = 0;
  // Divides Bel by its total mass and returns that mass (0 leaves an empty belief).
  virtual double Normalize() = 0;
  // Returns Σ Bel in double without changing the belief.
  virtual double TotalMass() = 0;
  // Returns the padded index of the most likely cell, the lowest index among equal maxima.
  virtual std::size_t ArgMax() = 0;
  // Returns H(Bel) = −Σ Bel ln Bel (eq. 3), accumulated in double in a fixed order.
  virtual double Entropy() = 0;
  // Recovery from a kidnapping: Bel ← (1 − ε)·Bel + ε·U with U uniform over the
  // backend's free cells and every angle, then renormalises; afterwards every
  // free cell holds mass. Returns the mass before renormalising. ε ≤ 0 changes nothing.
  virtual double MixUniform(double epsilon) = 0;
};

// What the exact and exhaustive expected entropies (§3.2) need from the belief.
class EntropyBackend {
 public:
  virtual ~EntropyBackend() = default;

  // Returns, for each of `offsets`, A_d = Σ Bel(l) over the cells l whose
  // expected bin in `table` at slice (it + offset) mod ntheta is d, for
  // d < num_bins: the input of the exact expected entropy, accumulated in double
  // in a fixed order. The sensors of a ring share one table, so one call may do
  // them all in one pass.
  virtual std::vector<std::vector<double>> RangeHistograms(const RangeTable& table,
                                                           const std::vector<int>& offsets,
                                                           int num_bins) = 0;
  // Returns E[H] = Σ_s p(s) H(Bel_s) by the literal double sum over readings s and
  // cells l (eq. 6), with P(s | d) = likelihood[s · num_bins + d] and Bel
  // normalised in double: the reference the fast methods are checked against.
  // O(|L|·|S|).
  virtual double ExhaustiveExpectedEntropy(const RangeTable& table, int offset,
                                           const std::vector<double>& likelihood, int num_bins) = 0;
};

// The operations a backend may run on its own fast path; the scheduling layer
// asks before it routes one (the others run as plain host loops, host_belief_ops.h).
enum class BackendOp { kMotion, kBeams, kNormalize, kEntropy, kRangeHistogram, kExhaustiveEntropy };

// A backend as the registry creates it: the filter's and expected entropy's
// operations on one resident belief.
class ComputeBackend : public FilterBackend, public EntropyBackend {
 public:
  // Returns whether this backend runs `op` on its own fast path (every op of a CPU backend).
  virtual bool Supports(BackendOp op) const = 0;
  // Returns a short description of what runs, e.g. "cpu AVX3 ×2 threads".
  virtual std::string Describe() const = 0;
};

}  // namespace amloc

#endif  // AMLOC_ENGINE_BACKEND_FILTER_BACKEND_H_
