#include "engine/vulkan/op_journal.h"

namespace amloc::vulkan {

void OpJournal::AddMotion(const MotionPlan& plan) {
  Entry entry;
  entry.kind = Kind::kMotion;
  entry.plan = plan;
  entries_.push_back(std::move(entry));
}

void OpJournal::AddBeams(const std::vector<BeamLikelihood>& beams, int num_bins) {
  Entry entry;
  entry.kind = Kind::kBeams;
  entry.rows.reserve(beams.size());
  for (const BeamLikelihood& beam : beams) {
    entry.rows.emplace_back(beam.log_likelihood, beam.log_likelihood + num_bins);
  }
  entry.beams = beams;
  entries_.push_back(std::move(entry));
}

void OpJournal::AddNormalize() {
  Entry entry;
  entry.kind = Kind::kNormalize;
  entries_.push_back(std::move(entry));
}

void OpJournal::Replay(FilterBackend& target) const {
  for (const Entry& entry : entries_) {
    switch (entry.kind) {
      case Kind::kMotion:
        target.ApplyMotion(entry.plan);
        break;
      case Kind::kBeams: {
        std::vector<BeamLikelihood> beams = entry.beams;
        for (std::size_t b = 0; b < beams.size(); ++b)
          beams[b].log_likelihood = entry.rows[b].data();
        target.ApplyBeams(beams);
        break;
      }
      case Kind::kNormalize:
        target.Normalize();
        break;
    }
  }
}

}  // namespace amloc::vulkan
