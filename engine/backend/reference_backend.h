// The reference backend: the filter's arithmetic as plain scalar loops over the
// whole dense grid, one thread, no skipping (its expected-entropy sums and
// recovery are the host loops of host_belief_ops.h). Slow; it is what the fast backends
// are tested and benchmarked against.
#ifndef AMLOC_ENGINE_BACKEND_REFERENCE_BACKEND_H_
#define AMLOC_ENGINE_BACKEND_REFERENCE_BACKEND_H_

#include <cstdint>
#include <memory>

#include "engine/backend/filter_backend.h"
#include "engine/sensor/range_table.h"

namespace amloc {

class ReferenceBackend : public ComputeBackend {
 public:
  // A backend over `tables.geometry` with `free_mask` ([y][x], row stride, 1 = free).
  ReferenceBackend(std::shared_ptr<const RangeTableSet> tables,
                   const AlignedBuffer<std::uint8_t>& free_mask);

  bool Supports(BackendOp) const override { return true; }
  std::string Describe() const override { return "reference (scalar, 1 thread)"; }
  void SetBelief(const Belief& belief) override {
    if (&belief != &belief_) belief_ = belief;
  }
  const Belief& GetBelief() override { return belief_; }
  UpdateResult ApplyMotion(const MotionPlan& plan) override;
  UpdateResult ApplyBeams(const std::vector<BeamLikelihood>& beams) override;
  double Normalize() override;
  double TotalMass() override { return amloc::TotalMass(belief_); }
  std::size_t ArgMax() override { return PeakIndex(belief_); }
  double Entropy() override;
  double MixUniform(double epsilon) override;
  std::vector<std::vector<double>> RangeHistograms(const RangeTable& table,
                                                   const std::vector<int>& offsets,
                                                   int num_bins) override;
  double ExhaustiveExpectedEntropy(const RangeTable& table, int offset,
                                   const std::vector<double>& likelihood, int num_bins) override;

 private:
  std::shared_ptr<const RangeTableSet> tables_;
  AlignedBuffer<std::uint8_t> free_mask_;
  GridGeometry geometry_;
  Belief belief_;
};

}  // namespace amloc

#endif  // AMLOC_ENGINE_BACKEND_REFERENCE_BACKEND_H_
