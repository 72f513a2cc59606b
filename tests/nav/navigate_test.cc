// A short closed loop: the active robot (greedy or by information rate) in the
// niche corridor, from a uniform belief, drives and scans for 30 simulated seconds and ends with
// less entropy than after its first scan.
#include <catch2/catch.hpp>

#include "engine/app/navigate_run.h"
#include "engine/grid/belief_window.h"
#include "tests/nav/nav_test_world.h"

namespace amloc {
namespace {

TEST_CASE("a short closed-loop active run reduces the entropy") {
  const NavPolicy policy = GENERATE(NavPolicy::kActive, NavPolicy::kLookahead);
  INFO("policy " << NavPolicyName(policy));
  const test::NicheWorld w = test::MakeNicheWorld();
  NavigateOptions options;
  options.world.map_path = "niche corridor";
  options.world.xy_res = 0.1;
  options.world.angles = 24;
  options.world.sonar = w.sonar;
  options.world.backend.kind = BackendKind::kCpu;
  options.world.backend.threads = 2;
  options.nav.target_reach = 6.0;
  options.policy = policy;
  options.start = Pose2{6.25, 1.15, kPi};
  options.budget_s = 30;
  options.seed = 4;
  Result<NavigateSummary> result = RunNavigate(options, w.world, nullptr);
  REQUIRE(result.ok());
  const NavigateSummary& s = result.value();
  INFO(s.ToJson().dump(2));
  CHECK(s.decisions >= 1);
  CHECK(s.scans >= 3);
  CHECK(s.final_state.entropy < s.entropy_first_scan - 1.0);
  CHECK(s.sim.emergency_stops == 0);
  CHECK(s.success);
}

TEST_CASE("mass near the pose counts the cells within 0.5 m and 15 degrees") {
  const test::NicheWorld w = test::MakeNicheWorld();
  const Belief belief = test::TwinBelief(w);
  const double xy = 0.5, theta = DegreesToRadians(15);
  CHECK(MassNearPose(belief, Pose2{4.05, 1.05, 0.1}, xy, theta) == Approx(0.5));
  CHECK(MassNearPose(belief, Pose2{4.05, 1.05, 0.5}, xy, theta) == Approx(0.0));  // 29° off
  CHECK(MassNearPose(belief, Pose2{4.6, 1.05, 0.0}, xy, theta) == Approx(0.0));   // 0.55 m off
}

}  // namespace
}  // namespace amloc
