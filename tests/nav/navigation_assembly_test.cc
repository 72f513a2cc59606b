// The navigation experiment's assembly from per-run records: each pair of
// policies compared run by run from the same starts (who was faster, who alone
// localized, the quartiles of the time differences).
#include "engine/app/navigation_assembly.h"

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>
#include <optional>
#include <vector>

#include "engine/app/json_file.h"
#include "tests/support/temp_dir.h"

namespace amloc {
namespace {

// Returns a row of `policy` that localized after `time_s` (failed when unset).
NavRunRow Row(const std::string& policy, std::optional<double> time_s) {
  NavRunRow r;
  r.policy = policy;
  r.time_s = time_s;
  return r;
}

TEST_CASE("the assembly compares every pair of policies run by run from the same starts") {
  const test::TempDir dir;
  // Runs 1-5: greedy against lookahead (and wander in runs 1-4 only, then failing).
  const std::vector<std::vector<NavRunRow>> runs = {
      {Row("active", 10.0), Row("lookahead", 6.0), Row("wander", 3.0)},
      {Row("active", 4.0), Row("lookahead", 4.0), Row("wander", 8.0)},
      {Row("active", 20.0), Row("lookahead", 12.0), Row("wander", std::nullopt)},
      {Row("active", std::nullopt), Row("lookahead", 30.0), Row("wander", std::nullopt)},
      {Row("active", 5.0), Row("lookahead", 7.0), Row("wander", std::nullopt)}};
  for (std::size_t i = 0; i < runs.size(); ++i) {
    REQUIRE(WriteNavRecord(dir.path(), NavRunRecord{static_cast<int>(i) + 1, runs[i]}).ok());
  }
  Result<NavigationTallies> assembled = AssembleNavigationExperiment(dir.path(), 5, {});
  REQUIRE(assembled.ok());
  const std::vector<PairedComparison>& paired = assembled.value().paired;
  REQUIRE(paired.size() == 3);  // active-lookahead, active-wander, lookahead-wander
  const PairedComparison& c = paired[0];
  CHECK(c.a == "active");
  CHECK(c.b == "lookahead");
  CHECK(c.both == 4);
  CHECK(c.a_faster == 1);  // run 5
  CHECK(c.b_faster == 2);  // runs 1 and 3
  CHECK(c.equal == 1);     // run 2
  CHECK(c.only_a == 0);
  CHECK(c.only_b == 1);  // run 4
  // Differences active − lookahead: 4, 0, 8, −2 → sorted −2, 0, 4, 8.
  CHECK(*c.difference_q25 == Approx(-0.5));
  CHECK(*c.difference_median == Approx(2.0));
  CHECK(*c.difference_q75 == Approx(5.0));
  CHECK(paired[1].b == "wander");
  CHECK(paired[1].both == 2);
  CHECK(paired[1].only_a == 2);  // runs 3 and 5
  CHECK(paired[2].a == "lookahead");
  CHECK(paired[2].only_a == 3);
  // summary.json carries the same.
  Result<nlohmann::json> summary = ReadJsonFile(dir.path() + "/summary.json");
  REQUIRE(summary.ok());
  const nlohmann::json& first = summary.value()["paired"][0];
  CHECK(first["b_faster"] == 2);
  CHECK(first["time_difference_s"]["median"].get<double>() == Approx(2.0));
}

TEST_CASE("a pair that never both localized has no time difference") {
  const test::TempDir dir;
  REQUIRE(
      WriteNavRecord(dir.path(), NavRunRecord{1, {Row("active", 3.0), Row("wall", std::nullopt)}})
          .ok());
  Result<NavigationTallies> assembled = AssembleNavigationExperiment(dir.path(), 1, {});
  REQUIRE(assembled.ok());
  REQUIRE(assembled.value().paired.size() == 1);
  const PairedComparison& c = assembled.value().paired[0];
  CHECK(c.both == 0);
  CHECK(c.only_a == 1);
  CHECK_FALSE(c.difference_median.has_value());
  Result<nlohmann::json> summary = ReadJsonFile(dir.path() + "/summary.json");
  REQUIRE(summary.ok());
  CHECK(summary.value()["paired"][0]["time_difference_s"].is_null());
}

}  // namespace
}  // namespace amloc
