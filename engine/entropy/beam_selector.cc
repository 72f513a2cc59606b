#include "engine/entropy/beam_selector.h"

namespace amloc {

Result<SensingPolicy> ParseSensingPolicy(const std::string& name) {
  if (name == "all") return SensingPolicy::kAllBeams;
  if (name == "entropy") return SensingPolicy::kEntropy;
  if (name == "random") return SensingPolicy::kRandom;
  return MakeError("", 0, "active_sensing", "expected entropy or random, got '" + name + "'");
}

std::string SensingPolicyName(SensingPolicy policy) {
  switch (policy) {
    case SensingPolicy::kAllBeams:
      return "all";
    case SensingPolicy::kEntropy:
      return "entropy";
    case SensingPolicy::kRandom:
      return "random";
  }
  return "";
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
