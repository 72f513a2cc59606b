// Simulated runs localize: the corridor along a path that passes the obstacle,
// the office along a path that enters a room (coarse grids so the tests are fast).
#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>
#include <string>

#include "engine/app/localize_run.h"
#include "engine/app/simulate_run.h"
#include "tests/support/temp_dir.h"

namespace amloc {
namespace {

// Simulates `waypoints` from `start` in maps/MAP and localizes the log from a uniform prior.
nlohmann::json SimulateAndLocalize(const std::string& map_name, Pose2 start,
                                   const std::string& waypoints, std::uint64_t seed) {
  const test::TempDir dir("amloc_localize_sim");
  SimulateOptions sim;
  sim.map_path = std::string(AMLOC_MAPS_DIR) + "/" + map_name + ".yaml";
  sim.start = start;
  sim.controller = ControllerKind::kWaypoints;
  sim.waypoints = ParsePoints(waypoints, "waypoints").value();
  sim.config.seed = seed;
  sim.duration_s = 200;
  sim.out_log = dir.File(map_name + "_sim_" + std::to_string(seed) + ".log");
  Result<SimulateResult> simulated = RunSimulate(sim, nullptr);
  REQUIRE(simulated.ok());
  CHECK(simulated.value().stats.emergency_stops == 0);

  LocalizeOptions options;
  options.world.map_path = sim.map_path;
  options.input.log_path = sim.out_log;
  options.world.sensor = SensorKind::kSonar;
  options.world.xy_res = 0.2;
  options.world.angles = 72;
  options.world.backend.threads = 2;
  Result<LocalizeSummary> summary = RunLocalize(options, nullptr);
  REQUIRE(summary.ok());
  return summary.value().ToJson();
}

TEST_CASE("A simulated robot localizes in the corridor along a path passing the obstacle") {
  // From the middle, heading west, then back east past the obstacle (x 13.1–13.9, south).
  const nlohmann::json s =
      SimulateAndLocalize("corridor", Pose2{9.0, 2.8, kPi}, "6,2.8 6,1.4 19,1.4", 5);
  INFO(s.dump(1));
  CHECK(s["complete"] == true);
  REQUIRE(!s["error_final"].is_null());
  CHECK(s["error_final"]["xy_m"].get<double>() < 0.5);
  CHECK(s["error_final"]["theta_deg"].get<double>() < 15.0);
  REQUIRE(!s["converged_step"].is_null());
  CHECK(s["fraction_within_after_first"].get<double>() > 0.8);
}

TEST_CASE("A simulated robot localizes in the office along a path entering a room") {
  // Along the corridor, through room D's 0.9 m door (x 14), round its screen and back out.
  const nlohmann::json s = SimulateAndLocalize(
      "office", Pose2{10.0, 5.15, 0.0},
      "14,5.15 14,6.75 15.45,6.75 15.45,8.2 14,8.6 15.45,8.2 15.45,6.75 14,6.75 14,5.15 11,5.15",
      8);
  INFO(s.dump(1));
  REQUIRE(!s["error_final"].is_null());
  CHECK(s["error_final"]["xy_m"].get<double>() < 0.5);
  CHECK(s["error_final"]["theta_deg"].get<double>() < 15.0);
  REQUIRE(!s["converged_step"].is_null());
}

}  // namespace
}  // namespace amloc
