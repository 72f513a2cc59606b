// End to end, in process: global localization over the first 60 scans of the
// real Intel Research Lab log (tests/data/intel_head.log.gz) on its map
// (maps/intel), at a coarse grid.
#include <catch2/catch.hpp>
#include <fstream>
#include <string>
#include <vector>

#include "engine/app/localize_run.h"
#include "tests/support/files.h"
#include "tests/support/intel.h"
#include "tests/support/temp_dir.h"

namespace amloc {
namespace {

using test::Split;
using test::TempDir;

const std::string kDataDir = AMLOC_TEST_DATA_DIR;

// Returns the Intel options at 0.2 m and 72 headings, writing poses and summary to `dir`.
LocalizeOptions IntelOptions(const TempDir& dir) {
  LocalizeOptions options = test::IntelLaserOptions(test::IntelLogPath(), 0.2, 72);
  test::WriteOutputsIn(dir, &options);
  return options;
}

TEST_CASE("RunLocalize: global localization on the Intel log converges") {
  TempDir dir("amloc_localize_test");
  const LocalizeOptions options = IntelOptions(dir);
  int steps_heard = 0;
  std::vector<std::string> warnings;
  Result<LocalizeSummary> run = RunLocalize(options, [&](const LocalizeProgress& p) {
    if (p.stage == LocalizeProgress::Stage::kStep) ++steps_heard;
    if (p.stage == LocalizeProgress::Stage::kWarning) warnings.push_back(p.message);
  });
  if (!run.ok()) FAIL(run.error().ToString());
  const nlohmann::json s = run.value().ToJson();
  CHECK(steps_heard == 60);
  CHECK(warnings.empty());

  // Convergence against the log's TRUEPOS reference poses (tolerance 0.5 m, 15°).
  CHECK(s.at("steps").get<int>() == 60);
  REQUIRE(s.at("first_within_step").is_number_integer());
  CHECK(s.at("first_within_step").get<int>() <= 10);
  REQUIRE(s.at("fraction_within_after_first").is_number());
  CHECK(s.at("fraction_within_after_first").get<double>() >= 0.9);
  REQUIRE(s.at("error_final").is_object());
  CHECK(s.at("error_final").at("xy_m").get<double>() < 0.5);
  CHECK(s.at("error_final").at("theta_deg").get<double>() < 15.0);
  CHECK(s.at("resets").get<int>() == 0);

  // The summary's fields.
  for (const char* key : {"x_m", "y_m", "theta_rad", "entropy"}) {
    INFO(key);
    CHECK(s.at("final").at(key).is_number());
  }
  CHECK(s.at("final").at("entropy").get<double>() >= 0);
  CHECK((s.at("converged_step").is_null() || s.at("converged_step").is_number_integer()));
  CHECK(s.at("timing").at("total_s").is_number());
  CHECK(s.at("timing").at("per_update_ms").get<double>() > 0);
  const nlohmann::json& grid = s.at("grid");
  CHECK(grid.at("ntheta").get<int>() == 72);
  CHECK(grid.at("xy_res_m").get<double>() == Approx(0.2));
  const long nx = grid.at("nx").get<long>(), ny = grid.at("ny").get<long>();
  CHECK(nx > 150);  // the map is about 40 m × 37 m
  CHECK(ny > 150);
  CHECK(grid.at("cells").get<long>() == nx * ny * 72);
  CHECK(s.at("backend").is_string());
  CHECK_FALSE(s.at("backend").get<std::string>().empty());

  // The file written is the summary returned.
  std::ifstream summary_file(options.outputs.summary_json);
  REQUIRE(summary_file);
  CHECK(nlohmann::json::parse(summary_file) == s);

  // The CSV: a header and one row per update.
  std::ifstream csv(options.outputs.poses_csv);
  REQUIRE(csv);
  std::string line;
  std::getline(csv, line);
  const std::vector<std::string> header = Split(line, ',');
  CHECK(line ==
        "step,time_s,x_m,y_m,theta_rad,entropy,error_xy_m,error_theta_deg,mode_mass,readings_used,"
        "sensor");
  std::vector<std::string> last;
  int rows = 0;
  while (std::getline(csv, line)) {
    ++rows;
    last = Split(line, ',');
    INFO("row " << rows << ": " << line);
    REQUIRE(last.size() == header.size());
    CHECK(std::stoi(last[0]) == rows);
    CHECK_FALSE(last[6].empty());  // the log has TRUEPOS for every scan
    CHECK(std::stoi(last[9]) > 0);
  }
  CHECK(rows == 60);
  REQUIRE(last.size() == header.size());
  CHECK(std::stod(last[2]) == Approx(s["final"]["x_m"].get<double>()).margin(1e-4));
  CHECK(std::stod(last[3]) == Approx(s["final"]["y_m"].get<double>()).margin(1e-4));
  CHECK(std::stod(last[6]) == Approx(s["error_final"]["xy_m"].get<double>()).margin(1e-4));
}

TEST_CASE("RunLocalize: max_steps stops early; errors name the file at fault") {
  TempDir dir("amloc_localize_test_errors");
  LocalizeOptions options = IntelOptions(dir);
  options.input.max_steps = 3;
  options.outputs.poses_csv.clear();
  Result<LocalizeSummary> run = RunLocalize(options, nullptr);
  REQUIRE(run.ok());
  CHECK(run.value().steps == 3);

  options.world.map_path = kDataDir + "/no/such/map.yaml";
  Result<LocalizeSummary> missing = RunLocalize(options, nullptr);
  REQUIRE_FALSE(missing.ok());
  CHECK(missing.error().file == options.world.map_path);

  options.world.map_path = kDataDir + "/engine/no_resolution.yaml";
  Result<LocalizeSummary> bad = RunLocalize(options, nullptr);
  REQUIRE_FALSE(bad.ok());
  CHECK(bad.error().field == "resolution");
  CHECK(bad.error().file == options.world.map_path);

  options.world.map_path = test::IntelMapPath();
  options.world.xy_res = 0.02;
  options.world.memory_limit_bytes = 100 << 20;
  Result<LocalizeSummary> big = RunLocalize(options, nullptr);
  REQUIRE_FALSE(big.ok());
  CHECK(big.error().code == ErrorCode::kRefusedMemory);
  CHECK_THAT(big.error().Message(), Catch::Contains("GiB") && Catch::Contains("xy_res"));
}

}  // namespace
}  // namespace amloc
