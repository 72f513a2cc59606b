// The CPU backend: Highway kernels (kernels/) threaded over θ slices with oneTBB.
// Each kernel call covers a run of whole rows of a slice (rows are contiguous,
// padding included), so calls are long. Per slice the backend keeps the span of
// rows that may hold mass; rows outside are exactly zero and skipped, which
// changes no result (0 stays 0 under every update) and makes a concentrated
// belief cheap.
#ifndef AMLOC_ENGINE_BACKEND_CPU_BACKEND_H_
#define AMLOC_ENGINE_BACKEND_CPU_BACKEND_H_

#include <tbb/enumerable_thread_specific.h>
#include <tbb/task_arena.h>

#include <cstdint>
#include <memory>
#include <vector>

#include "engine/backend/bin_changes.h"
#include "engine/backend/filter_backend.h"
#include "engine/sensor/range_table.h"

namespace amloc {

class CpuBackend : public ComputeBackend {
 public:
  // A backend over `tables.geometry` with `free_mask` ([y][x], row stride, 1 = free)
  // and `threads` worker threads (0 = all cores).
  CpuBackend(std::shared_ptr<const RangeTableSet> tables,
             const AlignedBuffer<std::uint8_t>& free_mask, int threads);

  bool Supports(BackendOp) const override { return true; }
  std::string Describe() const override;
  void SetBelief(const Belief& belief) override;
  const Belief& GetBelief() override {
    ApplyPendingScale();
    return belief_;
  }
  UpdateResult ApplyMotion(const MotionPlan& plan) override;
  UpdateResult ApplyBeams(const std::vector<BeamLikelihood>& beams) override;
  double Normalize() override;
  double TotalMass() override;
  std::size_t ArgMax() override;
  double Entropy() override;
  // On a dense belief, sweeps θ once with prefix sums over the places where the
  // table's bin changes (bin_changes.h; found on first use, 8 bytes per change),
  // all sensors in the same sweep (a ring's in one vector sum per group of cells);
  // on a sparse one, scatters row spans per sensor.
  std::vector<std::vector<double>> RangeHistograms(const RangeTable& table,
                                                   const std::vector<int>& offsets,
                                                   int num_bins) override;
  double ExhaustiveExpectedEntropy(const RangeTable& table, int offset,
                                   const std::vector<double>& likelihood, int num_bins) override;
  // One pass over the rows that hold mass or free cells.
  double MixUniform(double epsilon) override;

 private:
  // Rows [first, last] of a slice; empty when first > last.
  struct Span {
    int first = 0;
    int last = -1;
    bool empty() const { return first > last; }
    int rows() const { return last - first + 1; }
  };

  // Returns A_d for one offset by scattering each slice's row spans.
  std::vector<double> RangeHistogram(const RangeTable& table, int offset, int num_bins);
  // Returns where the bin of `table` changes along θ in blocks of `block_rows` rows,
  // found on first use.
  const BinChanges& BinChangesOf(const RangeTable& table, int num_bins, int block_rows);

  // Scales every slice by 1/total and trims zero rows off the ends of each span;
  // clears a pending renormalisation.
  void Renormalize(double total);
  // Trims slice `it`'s span of zero rows at its ends (all of it when its sum is 0).
  void TrimSpan(int it);
  // Applies the renormalisation a motion update left to the sensor update.
  void ApplyPendingScale();
  // Returns Σ slice_sums_ in slice order.
  double SumSlices() const;

  std::shared_ptr<const RangeTableSet> tables_;
  AlignedBuffer<std::uint8_t> free_mask_;
  GridGeometry geometry_;
  tbb::task_arena arena_;
  Belief belief_;
  Belief scratch_;                   // motion: shifted slices; sensor: log-likelihoods
  std::vector<Span> spans_;          // per slice of belief_
  std::vector<Span> scratch_spans_;  // per shifted slice during a motion update
  std::vector<double> slice_sums_;   // per slice, for fixed-order reductions
  double pending_total_ = 0;         // > 0: belief_ still to be divided by it
  std::vector<std::pair<const RangeTable*, std::unique_ptr<BinChanges>>> bin_changes_;
  // Per worker thread: one slice between the motion update's y and x passes.
  tbb::enumerable_thread_specific<AlignedBuffer<float>> y_pass_;
};

}  // namespace amloc

#endif  // AMLOC_ENGINE_BACKEND_CPU_BACKEND_H_
