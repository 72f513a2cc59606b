// The belief-changing operations a backend ran since its host copy of the belief
// was last in step with the device, kept so that after a device failure the same
// belief can be rebuilt on another backend: the host copy plus a replay. Entries
// are small (motion plans, log-likelihood rows), never beliefs.
#ifndef AMLOC_ENGINE_VULKAN_OP_JOURNAL_H_
#define AMLOC_ENGINE_VULKAN_OP_JOURNAL_H_

#include <cstddef>
#include <vector>

#include "engine/backend/filter_backend.h"
#include "engine/backend/motion_plan.h"

namespace amloc::vulkan {

class OpJournal {
 public:
  // Forgets every entry (the host copy of the belief is current again).
  void Clear() { entries_.clear(); }
  // Returns the number of entries.
  std::size_t size() const { return entries_.size(); }
  // Records a motion update.
  void AddMotion(const MotionPlan& plan);
  // Records a sensor update, copying the beams' log-likelihood rows (`num_bins` each).
  void AddBeams(const std::vector<BeamLikelihood>& beams, int num_bins);
  // Records a normalization.
  void AddNormalize();
  // Forgets the last entry (its operation is to count as failed).
  void DropLast() { entries_.pop_back(); }
  // Runs every entry, in order, on `target`.
  void Replay(FilterBackend& target) const;

 private:
  enum class Kind { kMotion, kBeams, kNormalize };
  struct Entry {
    Kind kind = Kind::kNormalize;
    MotionPlan plan;
    std::vector<BeamLikelihood> beams;  // tables and offsets; the rows are in `rows`
    std::vector<std::vector<float>> rows;
  };
  std::vector<Entry> entries_;
};

}  // namespace amloc::vulkan

#endif  // AMLOC_ENGINE_VULKAN_OP_JOURNAL_H_
