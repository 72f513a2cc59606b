// Markov localization on a position probability grid (paper §3.1): the belief,
// its motion update (eq. 1), sensor update (eq. 2), entropy (eq. 3) and estimate.
// The arithmetic runs in the ComputeBackend it is handed (engine/registry creates one).
#ifndef AMLOC_ENGINE_FILTER_MARKOV_FILTER_H_
#define AMLOC_ENGINE_FILTER_MARKOV_FILTER_H_

#include <cstdint>
#include <memory>
#include <vector>

#include "engine/backend/filter_backend.h"
#include "engine/filter/belief_filter.h"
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

// Returns the likelihood rows of `sensors` reading `ranges` under `model` (one per
// usable reading), counting the readings skipped into `counts`. Throws
// std::out_of_range for a sensor the rig does not have.
std::vector<BeamLikelihood> ReadingLikelihoods(const SensorModel& model,
                                               const std::vector<int>& sensors,
                                               const std::vector<double>& ranges,
                                               ReadingCounts& counts);

class MarkovFilter : public BeliefFilter {
 public:
  // A filter over `grid_map` with `model`, computing in `backend`; starts uniform.
  MarkovFilter(std::shared_ptr<const GridMap> grid_map, std::shared_ptr<const SensorModel> model,
               std::unique_ptr<ComputeBackend> backend, const OdometryNoise& noise);

  // Sets the belief to uniform over the free cells.
  void ResetUniform();
  // Replaces the belief (same geometry as the grid).
  void SetBelief(const Belief& belief);
  double Predict(const OdometryIncrement& increment) override;
  // All beams at once.
  ReadingCounts Correct(const std::vector<double>& ranges) override;
  ReadingCounts CorrectBeam(int k, double range) override;
  std::vector<double> RangeHistogram(int k) override;
  double MixUniform(double epsilon) override { return backend_->MixUniform(epsilon); }
  double Entropy() override { return backend_->Entropy(); }
  PoseEstimate Estimate() override {
    return EstimatePoseAt(backend_->GetBelief(), backend_->ArgMax());
  }
  Result<const Belief*> DenseBelief() override { return &belief(); }
  std::string Representation() const override { return "dense"; }
  std::string Describe() const override { return backend_->Describe(); }
  int resets() const override { return resets_; }
  // Returns the belief (downloaded from the backend when needed).
  const Belief& belief() { return backend_->GetBelief(); }
  // Returns the belief to change in place (the backend's, or its host copy);
  // CommitEditedBelief() must follow before any other call on the filter.
  Belief& EditableBelief();
  // Has the backend take up the belief changed through EditableBelief().
  void CommitEditedBelief() { backend_->SetBelief(backend_->GetBelief()); }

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
