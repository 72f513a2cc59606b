// Markov localization on a position probability grid (paper §3.1): the belief,
// its motion update (eq. 1), sensor update (eq. 2), entropy (eq. 3) and estimate.
// The arithmetic runs in the ComputeBackend it is handed (engine/registry creates one).
#ifndef AMLOC_ENGINE_FILTER_MARKOV_FILTER_H_
#define AMLOC_ENGINE_FILTER_MARKOV_FILTER_H_

#include <cstdint>
#include <memory>
#include <vector>

#include "engine/backend/filter_backend.h"
#include "engine/filter/motion_model.h"
#include "engine/filter/pose_estimate.h"
#include "engine/map/grid_map.h"
#include "engine/sensor/beam_model.h"
#include "engine/sensor/range_table.h"

namespace amloc {

// Everything that predicts a reading: the rig, its expected-range tables and the
// likelihood table M.
struct SensorModel {
  SensorRig rig;
  std::shared_ptr<const RangeTableSet> tables;
  LikelihoodTable likelihood;
};

// Returns the sensor model of `rig` on `grid_map` (casts the tables: the costly part).
SensorModel BuildSensorModel(const GridMap& grid_map, const SensorRig& rig,
                             const BeamModelParams& params);

// Counts of the readings offered to one sensor update.
struct ReadingCounts {
  int used = 0;
  int not_finite = 0;
  int non_positive = 0;
  int beyond_max = 0;
  int skipped() const { return not_finite + non_positive + beyond_max; }
};

class MarkovFilter {
 public:
  // A filter over `grid_map` with `model`, computing in `backend`; starts uniform.
  MarkovFilter(std::shared_ptr<const GridMap> grid_map, std::shared_ptr<const SensorModel> model,
               std::unique_ptr<ComputeBackend> backend, const OdometryNoise& noise);

  // Sets the belief to uniform over the free cells.
  void ResetUniform();
  // Replaces the belief (same geometry as the grid).
  void SetBelief(const Belief& belief);
  // Motion update by an odometry increment (eq. 1). Returns the mass kept on free cells.
  double Predict(const OdometryIncrement& increment);
  // Sensor update by one reading per sensor of the rig (eq. 2), all beams at once;
  // readings that are not (0, max_range] are skipped and counted.
  ReadingCounts Correct(const std::vector<double>& ranges);
  // Sensor update by a single beam: sensor `k` read `range`.
  ReadingCounts CorrectBeam(int k, double range);
  // Recovery from a kidnapping: Bel ← (1 − ε)·Bel + ε·uniform over the free
  // cells, normalised. Returns the mass before normalising (ε ≤ 0: no change).
  double MixUniform(double epsilon) {
    return backend_->MixUniform(epsilon);
  }
  // Returns the entropy of the belief (eq. 3).
  double Entropy() { return backend_->Entropy(); }
  // Returns the point estimate of the belief.
  PoseEstimate Estimate() { return EstimatePoseAt(backend_->GetBelief(), backend_->ArgMax()); }
  // Returns the belief (downloaded from the backend when needed).
  const Belief& belief() { return backend_->GetBelief(); }
  // Number of times the belief died (no mass left) and was reset to uniform.
  int resets() const { return resets_; }

  // Returns the backend holding the belief, for further operations on it.
  ComputeBackend& backend() { return *backend_; }
  const GridMap& grid_map() const { return *grid_map_; }
  const SensorModel& model() const { return *model_; }
  const OdometryNoise& noise() const { return noise_; }

 private:
  ReadingCounts CorrectBeams(const std::vector<int>& sensors, const std::vector<double>& ranges);

  std::shared_ptr<const GridMap> grid_map_;
  std::shared_ptr<const SensorModel> model_;
  std::unique_ptr<ComputeBackend> backend_;
  OdometryNoise noise_;
  int resets_ = 0;
};

}  // namespace amloc

#endif  // AMLOC_ENGINE_FILTER_MARKOV_FILTER_H_
