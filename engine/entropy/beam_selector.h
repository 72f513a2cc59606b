// Active sensing (paper §4.2): which single beam to read next — the one with the
// lowest expected entropy of the next belief, or one at random (the passive
// baseline).
#ifndef AMLOC_ENGINE_ENTROPY_BEAM_SELECTOR_H_
#define AMLOC_ENGINE_ENTROPY_BEAM_SELECTOR_H_

#include <cstdint>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "engine/common/enum_names.h"
#include "engine/common/status.h"
#include "engine/entropy/entropy_scheduler.h"
#include "engine/filter/markov_filter.h"

namespace amloc {

enum class SensingPolicy {
  kAllBeams,  // passive: every beam of every scan
  kEntropy,   // one beam per step, the minimum expected entropy
  kRandom,    // one beam per step, uniformly at random
};

// The names of each SensingPolicy, as options and outputs spell them.
inline constexpr EnumName<SensingPolicy> kSensingPolicyNames[] = {
    {SensingPolicy::kAllBeams, "all"},
    {SensingPolicy::kEntropy, "entropy"},
    {SensingPolicy::kRandom, "random"}};

// Returns the policy's name.
std::string SensingPolicyName(SensingPolicy policy);

class BeamSelector {
 public:
  // A selector for `policy`, ranking by `method`, drawing random choices from `seed`.
  BeamSelector(SensingPolicy policy, EntropyMethod method, std::uint64_t seed)
      : policy_(policy), method_(method), random_(seed) {}

  // Returns the sensor to read among `candidates` (non-empty), given the filter's
  // current belief.
  int Choose(MarkovFilter& filter, const std::vector<int>& candidates);
  // The same with the exact method on any belief, from its range histograms
  // (BeliefFilter::RangeHistogram) and the likelihood table M.
  int ChooseByHistograms(BeliefFilter& filter, const LikelihoodTable& likelihood,
                         const std::vector<int>& candidates);
  SensingPolicy policy() const { return policy_; }
  // With `validate`, each ranking by Choose also runs exhaustive beside it.
  void Validate(bool validate) { validate_ = validate; }
  // Returns the report of Choose's last ranking (none when it drew or took the only candidate).
  const std::optional<EntropyReport>& last_report() const { return last_report_; }
  // Returns the random engine's state as text, and sets it back from such text
  // (false when `state` is not one): what a checkpoint keeps.
  std::string EngineState() const;
  bool SetEngineState(const std::string& state);
  EntropyMethod method() const { return method_; }

 private:
  // Sets `chosen` and returns true when no ranking is needed: a random policy
  // draws, a single candidate is taken.
  bool Drawn(const std::vector<int>& candidates, int& chosen);

  SensingPolicy policy_;
  EntropyMethod method_;
  std::mt19937_64 random_;
  bool validate_ = false;
  std::optional<EntropyReport> last_report_;
};

}  // namespace amloc

#endif  // AMLOC_ENGINE_ENTROPY_BEAM_SELECTOR_H_
