// A short closed loop: the active robot in the niche corridor, from a uniform
// belief, drives and scans for 30 simulated seconds and ends with less entropy
// than after its first scan.
#include <catch2/catch.hpp>

#include "engine/app/navigate_run.h"
#include "tests/nav/nav_test_world.h"

namespace amloc {
namespace {

TEST_CASE("a short closed-loop active run reduces the entropy") {
  const test::NicheWorld w = test::MakeNicheWorld();
  NavigateOptions options;
  options.world.map_path = "niche corridor";
  options.world.xy_res = 0.1;
  options.world.angles = 24;
  options.world.sonar = w.sonar;
  options.world.backend.kind = BackendKind::kCpu;
  options.world.backend.threads = 2;
  options.nav.target_reach = 6.0;
  options.policy = NavPolicy::kActive;
  options.start = Pose2{6.25, 1.15, kPi};
  options.budget_s = 30;
  options.seed = 4;
  Result<nlohmann::json> result = RunNavigate(options, w.world, nullptr);
  REQUIRE(result.ok());
  const nlohmann::json& s = result.value();
  INFO(s.dump(2));
  CHECK(s["decisions"].get<int>() >= 1);
  CHECK(s["scans"].get<int>() >= 3);
  CHECK(s["final"]["entropy"].get<double>() < s["entropy_first_scan"].get<double>() - 1.0);
  CHECK(s["sim"]["emergency_stops"].get<int>() == 0);
  CHECK(s["success"].get<bool>());
}

TEST_CASE("mass near the pose counts the cells within 0.5 m and 15 degrees") {
  const test::NicheWorld w = test::MakeNicheWorld();
  const Belief belief = test::TwinBelief(w);
  CHECK(MassNearPose(belief, Pose2{4.05, 1.05, 0.1}, Tolerance{}) == Approx(0.5));
  CHECK(MassNearPose(belief, Pose2{4.05, 1.05, 0.5}, Tolerance{}) == Approx(0.0));  // 29° off
  CHECK(MassNearPose(belief, Pose2{4.6, 1.05, 0.0}, Tolerance{}) == Approx(0.0));   // 0.55 m off
}

}  // namespace
}  // namespace amloc
