// The belief's sidecar records the model that computed it; `amloc entropy` uses
// what it records and refuses a different sensor, beam model or grid, naming both.
#include <catch2/catch.hpp>

#include "engine/app/belief_model.h"
#include "engine/app/entropy_run.h"
#include "engine/app/localize_run.h"
#include "tests/support/intel.h"
#include "tests/support/temp_dir.h"

namespace amloc {
namespace {

TEST_CASE("entropy takes the sensor and model from the belief's sidecar, or refuses a mismatch") {
  test::TempDir dir;
  LocalizeOptions run = test::IntelLaserOptions(test::IntelLogPath(), 0.4, 36);
  run.input.max_steps = 3;
  run.world.beam_model.hit_sigma = 0.2;
  run.outputs.belief_out = dir.File("b.npy");
  REQUIRE(RunLocalize(run, {}).ok());

  EntropyOptions options;
  options.world.map_path = run.world.map_path;
  options.world.sensor = SensorKind::kSonar;  // the default a user would not have typed
  options.belief_path = run.outputs.belief_out;
  options.log_path = run.input.log_path;
  SECTION("what is left open comes from the record") {
    const Result<EntropyRunResult> result = RunEntropy(options);
    REQUIRE(result.ok());
    CHECK(result.value().sensor == "laser");
  }
  SECTION("a different sensor is refused with both named") {
    options.from_belief.sensor = false;
    const Result<EntropyRunResult> result = RunEntropy(options);
    REQUIRE_FALSE(result.ok());
    CHECK(result.error().field == "sensor");
    CHECK(result.error().message.find("computes with sonar, the belief was computed with laser") !=
          std::string::npos);
  }
  SECTION("a different beam model is refused, naming the parameter") {
    options.from_belief.beam_model = false;
    options.world.beam_model.hit_sigma = 0.15;
    const Result<EntropyRunResult> result = RunEntropy(options);
    REQUIRE_FALSE(result.ok());
    CHECK(result.error().field == "hit_sigma");
    CHECK(result.error().message.find("0.15") != std::string::npos);
    CHECK(result.error().message.find("0.2") != std::string::npos);
  }
  SECTION("a grid other than the belief's is refused, not ignored") {
    options.grid_given = true;
    options.world.xy_res = 0.4;
    options.world.angles = 72;
    const Result<EntropyRunResult> result = RunEntropy(options);
    REQUIRE_FALSE(result.ok());
    CHECK(result.error().field == "angles");
    CHECK(result.error().message.find("0.4 m x 36 angles") != std::string::npos);
  }
}

TEST_CASE("A malformed model record names the sidecar's field") {
  const nlohmann::json extra = {{"model", {{"sensor", "radar"}}}};
  const auto read = ReadRecordedModel(extra, "b.json");
  REQUIRE_FALSE(read.ok());
  CHECK(read.error().file == "b.json");
  CHECK(read.error().field == "extra.model.sensor");
  const nlohmann::json no_sigma = {
      {"model", {{"sensor", "laser"}, {"beams", 24}, {"max_range_m", 20}, {"bin_width_m", 0.1}}}};
  const auto missing = ReadRecordedModel(no_sigma, "b.json");
  REQUIRE_FALSE(missing.ok());
  CHECK(missing.error().field == "extra.model.beam_model.hit_sigma_m");
  CHECK_FALSE(ReadRecordedModel(nlohmann::json::object(), "b.json").value().has_value());
}

}  // namespace
}  // namespace amloc
