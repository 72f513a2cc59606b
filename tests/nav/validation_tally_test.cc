// The navigation run's validation summary: the mean deviation and its mean size
// over every compared target, and how often the chosen target is the reference's
// best or among its best two.
#include "engine/app/validation_tally.h"

#include <catch2/catch.hpp>
#include <vector>

namespace amloc {
namespace {

// Returns a validation whose targets deviate by `deviations` (mixture − sampled),
// with the chosen target at `rank` by the reference.
DecisionValidation Validation(const std::vector<double>& deviations, int rank) {
  DecisionValidation v;
  for (double d : deviations) {
    ValidatedTarget t;
    t.sampled = 2.0;
    t.mixture = 2.0 + d;
    v.targets.push_back(t);
  }
  v.chosen_rank = rank;
  v.chosen_agrees = rank == 0;
  return v;
}

TEST_CASE("the validation tally averages deviations and their sizes and ranks the choices") {
  ValidationTally tally;
  CHECK_FALSE(tally.MeanAbsDeviation().has_value());
  CHECK_FALSE(tally.BestTwoRate().has_value());
  tally.Add(1, 1.0, Validation({0.5, -0.25}, 0));
  tally.Add(2, 5.0, Validation({-0.75, 0.5}, 1));
  tally.Add(3, 9.0, Validation({0.0, 0.25}, 2));
  tally.Add(4, 12.0, Validation({1.0, -1.0}, 3));
  CHECK(tally.targets_compared == 8);
  CHECK(*tally.MeanDeviation() == Approx(0.25 / 8));
  CHECK(*tally.MeanAbsDeviation() == Approx(4.25 / 8));
  CHECK(tally.chosen_agrees == 1);
  CHECK(tally.chosen_in_best_two == 2);
  CHECK(*tally.BestTwoRate() == Approx(0.5));
  const nlohmann::json j = tally.ToJson();
  CHECK(j["chosen_in_best_two"] == 2);
  CHECK(j["per_decision"][2]["chosen_rank"] == 2);
}

}  // namespace
}  // namespace amloc
