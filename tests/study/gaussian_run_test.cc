// The §3.4 Gaussian expected entropy over whole active-sensing runs: with its
// self-check the scheduler stays within 0.05 nats of exhaustive on every
// reading, falling back to exact where the mixture cannot stand for the belief,
// and the validated records and summary say how often it did.
#include <catch2/catch.hpp>
#include <string>

#include "engine/app/json_file.h"
#include "engine/app/sensing_experiment.h"
#include "tests/support/temp_dir.h"

namespace amloc {
namespace {

// Runs a validated, gaussian-ranked active-sensing experiment on `map`; returns
// the summary's validation of the entropy policy.
nlohmann::json ValidatedRun(const std::string& map, const std::string& out_dir) {
  SensingExperimentOptions o;
  o.world.map_path = std::string(AMLOC_MAPS_DIR) + "/" + map;
  o.world.xy_res = 0.4;  // coarse: exhaustive runs beside every ranking
  o.world.angles = 36;
  o.method = EntropyMethod::kGaussian;
  o.validate = true;
  o.runs = 2;
  o.steps = 15;
  o.seed = 5;
  o.out_dir = out_dir;
  Result<SensingExperimentResult> r = RunSensingExperiment(o, nullptr);
  REQUIRE(r.ok());
  REQUIRE(r.value().summary["entropy"].contains("validation"));
  return r.value().summary["entropy"]["validation"];
}

TEST_CASE("gaussian holds to 0.05 nats of exhaustive at every reading of a run, or falls back") {
  test::TempDir tmp;
  for (const char* map : {"corridor.yaml", "office.yaml"}) {
    const nlohmann::json v = ValidatedRun(map, tmp.File(map));
    INFO(map << ": " << v.dump());
    CHECK(v["readings"] == 30);
    CHECK(v["max_abs_deviation_nats"].get<double>() <= 0.05);
    // One beam a step keeps the belief spread: the check distrusts the mixture on
    // most readings (were it never used, the check would be doing nothing).
    CHECK(v["gaussian_fallbacks"].get<int>() > 15);
  }
}

TEST_CASE("a validated run keeps each reading's deviation and fallback in its records") {
  test::TempDir tmp;
  ValidatedRun("corridor.yaml", tmp.File("c"));
  Result<nlohmann::json> record = ReadJsonFile(tmp.File("c") + "/run_01.json");
  REQUIRE(record.ok());
  const nlohmann::json& v = record.value()["validation"];
  REQUIRE(v["deviation_nats"].size() == 15);
  REQUIRE(v["fell_back"].size() == 15);
  for (const auto& d : v["deviation_nats"]) CHECK(d.get<double>() <= 0.05);
}

}  // namespace
}  // namespace amloc
