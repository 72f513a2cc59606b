#include "engine/app/validation_tally.h"

#include <cmath>

#include "engine/io/json_optional.h"

namespace amloc {

void ValidationTally::Add(int decision, double time_s, const DecisionValidation& validation) {
  if (per_decision.empty() || validation.max_abs_deviation > max_abs_deviation) {
    max_abs_deviation = validation.max_abs_deviation;
    max_deviation_standard_error = validation.max_deviation_standard_error;
  }
  chosen_agrees += validation.chosen_agrees ? 1 : 0;
  chosen_in_best_two += validation.chosen_rank <= 1 ? 1 : 0;
  targets_compared += static_cast<int>(validation.targets.size());
  time_ms += validation.time_ms;
  for (const ValidatedTarget& t : validation.targets) {
    deviation_sum += t.mixture - t.sampled;
    abs_deviation_sum += std::fabs(t.mixture - t.sampled);
  }
  per_decision.push_back({decision, time_s, validation});
}

std::optional<double> ValidationTally::MeanDeviation() const {
  if (targets_compared == 0) return std::nullopt;
  return deviation_sum / targets_compared;
}

std::optional<double> ValidationTally::MeanAbsDeviation() const {
  if (targets_compared == 0) return std::nullopt;
  return abs_deviation_sum / targets_compared;
}

std::optional<double> ValidationTally::BestTwoRate() const {
  if (per_decision.empty()) return std::nullopt;
  return static_cast<double>(chosen_in_best_two) / static_cast<int>(per_decision.size());
}

std::optional<double> ValidationTally::AgreementRate() const {
  if (per_decision.empty()) return std::nullopt;
  return static_cast<double>(chosen_agrees) / static_cast<int>(per_decision.size());
}

nlohmann::json ValidationTally::ToJson() const {
  nlohmann::json decisions = nlohmann::json::array();
  for (const ValidatedDecision& d : per_decision) {
    const DecisionValidation& v = d.validation;
    nlohmann::json targets = nlohmann::json::array();
    for (const ValidatedTarget& t : v.targets) {
      targets.push_back({{"ahead_m", t.ahead},
                         {"left_m", t.left},
                         {"cost", t.cost},
                         {"mixture", t.mixture},
                         {"sampled", t.sampled},
                         {"standard_error", t.standard_error}});
    }
    decisions.push_back({{"decision", d.decision},
                         {"time_s", d.time_s},
                         {"max_abs_deviation", v.max_abs_deviation},
                         {"max_deviation_standard_error", v.max_deviation_standard_error},
                         {"chosen_agrees", v.chosen_agrees},
                         {"chosen_rank", v.chosen_rank},
                         {"targets", targets}});
  }
  return {{"decisions", static_cast<int>(per_decision.size())},
          {"targets_compared", targets_compared},
          {"samples_per_target", samples_per_target},
          {"max_abs_deviation", max_abs_deviation},
          {"max_deviation_standard_error", max_deviation_standard_error},
          {"mean_deviation", OrNull(MeanDeviation())},
          {"mean_abs_deviation", OrNull(MeanAbsDeviation())},
          {"chosen_agrees", chosen_agrees},
          {"agreement_rate", OrNull(AgreementRate())},
          {"chosen_in_best_two", chosen_in_best_two},
          {"best_two_rate", OrNull(BestTwoRate())},
          {"time_ms", time_ms},
          {"per_decision", decisions}};
}

}  // namespace amloc
