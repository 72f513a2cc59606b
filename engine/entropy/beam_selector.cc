#include "engine/entropy/beam_selector.h"

namespace amloc {

std::string SensingPolicyName(SensingPolicy policy) { return NameOf(policy, kSensingPolicyNames); }

bool BeamSelector::Drawn(const std::vector<int>& candidates, int& chosen) {
  if (policy_ != SensingPolicy::kRandom && candidates.size() != 1) return false;
  // Modulo of a 64-bit draw: the bias is below 2^-58 for any rig size.
  chosen = candidates[random_() % candidates.size()];
  return true;
}

int BeamSelector::Choose(MarkovFilter& filter, const std::vector<int>& candidates) {
  int chosen = -1;
  if (Drawn(candidates, chosen)) return chosen;
  EntropyRequest request;
  request.method = method_;
  request.sensors = candidates;
  return ComputeExpectedEntropies(filter.backend(), filter.grid_map(), filter.model(), request)
      .best;
}

int BeamSelector::ChooseByHistograms(BeliefFilter& filter, const LikelihoodTable& likelihood,
                                     const std::vector<int>& candidates) {
  int chosen = -1;
  if (Drawn(candidates, chosen)) return chosen;
  // E_k[H] = H(Bel) − I_k: the lowest expected entropy is the highest information.
  int best = candidates[0];
  double most = -1;
  for (int k : candidates) {
    std::vector<double> mass = filter.RangeHistogram(k);
    double total = 0;
    for (double m : mass) total += m;
    if (total > 0) {
      for (double& m : mass) m /= total;
    }
    const double information = MutualInformation(mass, likelihood);
    if (information > most) {
      most = information;
      best = k;
    }
  }
  return best;
}

}  // namespace amloc
