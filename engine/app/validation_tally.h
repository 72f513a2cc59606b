// The validation of a navigation run's decisions against the sampled full-grid
// reference (NavigateOptions::validate), accumulated decision by decision.
#ifndef AMLOC_ENGINE_APP_VALIDATION_TALLY_H_
#define AMLOC_ENGINE_APP_VALIDATION_TALLY_H_

#include <nlohmann/json.hpp>
#include <optional>
#include <vector>

#include "engine/nav/decision_validation.h"

namespace amloc {

// One validated decision.
struct ValidatedDecision {
  int decision = 0;  // 1-based
  double time_s = 0;
  DecisionValidation validation;
};

// The summary's `validation`.
struct ValidationTally {
  int samples_per_target = 0;
  int targets_compared = 0;
  double max_abs_deviation = 0;             // over all compared targets (nats)
  double max_deviation_standard_error = 0;  // the reference's there
  double deviation_sum = 0;                 // Σ mixture − sampled over the targets
  double abs_deviation_sum = 0;             // Σ |mixture − sampled| over the targets
  int chosen_agrees = 0;
  int chosen_in_best_two = 0;  // decisions whose chosen target is the reference's best or second
  double time_ms = 0;
  std::vector<ValidatedDecision> per_decision;

  // Adds decision number `decision`, validated at `time_s`.
  void Add(int decision, double time_s, const DecisionValidation& validation);
  // Returns the mean mixture − sampled deviation, or nullopt when nothing was compared.
  std::optional<double> MeanDeviation() const;
  // Returns the mean |mixture − sampled|, or nullopt when nothing was compared.
  std::optional<double> MeanAbsDeviation() const;
  // Returns the share of decisions whose chosen target is among the reference's
  // best two, or nullopt when none.
  std::optional<double> BestTwoRate() const;
  // Returns the share of decisions whose chosen target agrees, or nullopt when none.
  std::optional<double> AgreementRate() const;
  // Returns the summary's `validation` object.
  nlohmann::json ToJson() const;
};

}  // namespace amloc

#endif  // AMLOC_ENGINE_APP_VALIDATION_TALLY_H_
