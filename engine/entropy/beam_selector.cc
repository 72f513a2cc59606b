#include "engine/entropy/beam_selector.h"

namespace amloc {

std::string SensingPolicyName(SensingPolicy policy) {
  return NameOf(policy, kSensingPolicyNames);
}

int BeamSelector::Choose(MarkovFilter& filter, const std::vector<int>& candidates) {
  if (policy_ == SensingPolicy::kRandom || candidates.size() == 1) {
    // Modulo of a 64-bit draw: the bias is below 2^-58 for any rig size.
    return candidates[random_() % candidates.size()];
  }
  EntropyRequest request;
  request.method = method_;
  request.sensors = candidates;
  return ComputeExpectedEntropies(filter.backend(), filter.grid_map(), filter.model(), request)
      .best;
}

}  // namespace amloc
