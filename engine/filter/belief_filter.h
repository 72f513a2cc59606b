// What a localization run asks of its belief, whatever holds it: the dense grid
// (MarkovFilter) or the adaptive tiles (engine/adaptive). Drivers that only
// predict, correct, mix and read the estimate take this interface.
#ifndef AMLOC_ENGINE_FILTER_BELIEF_FILTER_H_
#define AMLOC_ENGINE_FILTER_BELIEF_FILTER_H_

#include <string>
#include <vector>

#include "engine/common/status.h"
#include "engine/filter/motion_model.h"
#include "engine/filter/pose_estimate.h"
#include "engine/grid/belief.h"

namespace amloc {

// Counts of the readings offered to one sensor update.
struct ReadingCounts {
  int used = 0;
  int not_finite = 0;
  int non_positive = 0;
  int beyond_max = 0;
  int skipped() const { return not_finite + non_positive + beyond_max; }
};

class BeliefFilter {
 public:
  virtual ~BeliefFilter() = default;

  // Motion update by an odometry increment (eq. 1). Returns the mass kept on free cells.
  virtual double Predict(const OdometryIncrement& increment) = 0;
  // Sensor update by one reading per sensor of the rig (eq. 2); readings that are
  // not (0, max_range] are skipped and counted.
  virtual ReadingCounts Correct(const std::vector<double>& ranges) = 0;
  // Sensor update by a single beam: sensor `k` read `range`.
  virtual ReadingCounts CorrectBeam(int k, double range) = 0;
  // Recovery from a kidnapping: Bel ← (1 − ε)·Bel + ε·uniform over the free
  // cells, normalised. Returns the mass before normalising (ε ≤ 0: no change).
  virtual double MixUniform(double epsilon) = 0;
  // Returns the entropy of the belief (eq. 3) on the fine grid.
  virtual double Entropy() = 0;
  // Returns the point estimate of the belief (grid frame).
  virtual PoseEstimate Estimate() = 0;
  // Returns A_d = Σ Bel over the cells whose expected bin for sensor `k` is d, for
  // every bin d: the input of the exact expected entropy (paper §3.2).
  virtual std::vector<double> RangeHistogram(int k) = 0;
  // Returns the belief on the fine grid, or an error when it cannot be held densely.
  virtual Result<const Belief*> DenseBelief() = 0;
  // Returns "dense" or "adaptive".
  virtual std::string Representation() const = 0;
  // Returns a short description of where and how the belief is computed.
  virtual std::string Describe() const = 0;
  // Number of times the belief died (no mass left) and was reset to uniform.
  virtual int resets() const = 0;
};

}  // namespace amloc

#endif  // AMLOC_ENGINE_FILTER_BELIEF_FILTER_H_
