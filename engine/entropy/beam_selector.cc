#include "engine/entropy/beam_selector.h"

#include <algorithm>
#include <sstream>

namespace amloc {

std::string SensingPolicyName(SensingPolicy policy) { return NameOf(policy, kSensingPolicyNames); }

std::string BeamSelector::EngineState() const {
  std::ostringstream out;
  out << random_;
  return out.str();
}

bool BeamSelector::SetEngineState(const std::string& state) {
  std::istringstream in(state);
  std::mt19937_64 engine;
  in >> engine;
  if (in.fail()) return false;
  random_ = engine;
  return true;
}

bool BeamSelector::Drawn(const std::vector<int>& candidates, int& chosen) {
  if (policy_ != SensingPolicy::kRandom && candidates.size() != 1) return false;
  // Modulo of a 64-bit draw: the bias is below 2^-58 for any rig size.
  chosen = candidates[random_() % candidates.size()];
  return true;
}

int BeamSelector::Choose(MarkovFilter& filter, const std::vector<int>& candidates) {
  last_report_.reset();
  int chosen = -1;
  if (Drawn(candidates, chosen)) return chosen;
  EntropyRequest request;
  request.method = method_;
  request.sensors = candidates;
  request.validate = validate_;
  last_report_ =
      ComputeExpectedEntropies(filter.backend(), filter.grid_map(), filter.model(), request);
  return last_report_->best;
}

int BeamSelector::ChooseByHistograms(BeliefFilter& filter, const LikelihoodTable& likelihood,
                                     const std::vector<int>& candidates) {
  int chosen = -1;
  if (Drawn(candidates, chosen)) return chosen;
  // The lowest expected entropy is the most information: no need for H(Bel).
  const std::vector<double> information = InformationByHistograms(filter, likelihood, candidates);
  return candidates[std::max_element(information.begin(), information.end()) - information.begin()];
}

}  // namespace amloc
