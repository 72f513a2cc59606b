// The re-plan rule of active navigation: each reason fires when it should and
// not before, and stalled targets are remembered for stall_memory_s, relative to
// the robot.
#include <catch2/catch.hpp>

#include "engine/nav/replan_rule.h"

namespace amloc {
namespace {

ReplanParams Params() {
  ReplanParams p;
  p.entropy_drop = 1.0;
  p.period_s = 20;
  p.stuck_time_s = 6;
  p.progress_m = 0.15;
  p.stall_memory_s = 60;
  return p;
}

// Returns a rule that decided once at time 0 with the robot at the origin and entropy 10.
ReplanRule AfterFirstDecision() {
  ReplanRule rule(Params(), Pose2{});
  const auto reason = rule.Check(0, Pose2{}, 10, false);
  REQUIRE(reason == ReplanReason::kFirst);
  rule.Decided(*reason, 0, Pose2{}, 10);
  return rule;
}

TEST_CASE("the reasons have the names of the decisions CSV") {
  CHECK(ReplanReasonName(ReplanReason::kFirst) == "first");
  CHECK(ReplanReasonName(ReplanReason::kReached) == "reached");
  CHECK(ReplanReasonName(ReplanReason::kBelief) == "belief");
  CHECK(ReplanReasonName(ReplanReason::kPeriod) == "period");
  CHECK(ReplanReasonName(ReplanReason::kStuck) == "stuck");
}

TEST_CASE("the first check decides, and again until a decision is recorded") {
  ReplanRule rule(Params(), Pose2{});
  CHECK(rule.Check(0.5, Pose2{}, 10, false) == ReplanReason::kFirst);
  CHECK(rule.Check(1.0, Pose2{}, 10, true) == ReplanReason::kFirst);
}

TEST_CASE("reaching the target re-plans at once") {
  ReplanRule rule = AfterFirstDecision();
  CHECK_FALSE(rule.Check(0.5, Pose2{0.5, 0, 0}, 10, false));
  CHECK(rule.Check(1.0, Pose2{1.0, 0, 0}, 10, true) == ReplanReason::kReached);
}

TEST_CASE("the belief re-plans once the entropy fell by more than the drop") {
  ReplanRule rule = AfterFirstDecision();
  CHECK_FALSE(rule.Check(0.5, Pose2{0.5, 0, 0}, 9.0, false));  // fell by exactly 1
  CHECK(rule.Check(1.0, Pose2{1.0, 0, 0}, 8.9, false) == ReplanReason::kBelief);
}

TEST_CASE("the period re-plans after period_s and not before") {
  ReplanRule rule = AfterFirstDecision();
  double x = 0;
  for (double t = 0.5; t < 20; t += 0.5) {
    x += 0.2;  // steady progress: never stuck
    REQUIRE_FALSE(rule.Check(t, Pose2{x, 0, 0}, 10, false));
  }
  CHECK(rule.Check(20, Pose2{x + 0.2, 0, 0}, 10, false) == ReplanReason::kPeriod);
}

TEST_CASE("the robot is stuck after stuck_time_s without progress_m of progress") {
  ReplanRule rule = AfterFirstDecision();
  CHECK_FALSE(rule.Check(3, Pose2{0.1, 0, 0}, 10, false));
  CHECK_FALSE(rule.Check(5.5, Pose2{0.14, 0, 0}, 10, false));
  CHECK(rule.Check(6, Pose2{0.14, 0, 0}, 10, false) == ReplanReason::kStuck);
}

TEST_CASE("progress restarts the stuck clock") {
  ReplanRule rule = AfterFirstDecision();
  CHECK_FALSE(rule.Check(4, Pose2{0.2, 0, 0}, 10, false));  // 0.2 m: progress at t = 4
  CHECK_FALSE(rule.Check(9.5, Pose2{0.25, 0, 0}, 10, false));
  CHECK(rule.Check(10, Pose2{0.25, 0, 0}, 10, false) == ReplanReason::kStuck);
}

TEST_CASE("a decision restarts the period and the stuck clocks and the entropy reference") {
  ReplanRule rule = AfterFirstDecision();
  REQUIRE(rule.Check(6, Pose2{}, 10, false) == ReplanReason::kStuck);
  rule.Decided(ReplanReason::kStuck, 6, Pose2{}, 5);
  CHECK(rule.stuck_replans() == 1);
  CHECK_FALSE(rule.Check(11.5, Pose2{}, 4.5, false));  // not stuck before t = 12, entropy 5 - 0.5
  CHECK(rule.Check(12, Pose2{}, 3.9, false) == ReplanReason::kBelief);
}

TEST_CASE("stuck does not fire while another reason does, and only stuck is counted") {
  ReplanRule rule = AfterFirstDecision();
  CHECK(rule.Check(20, Pose2{}, 10, false) == ReplanReason::kPeriod);
  rule.Decided(ReplanReason::kPeriod, 20, Pose2{}, 10);
  CHECK(rule.stuck_replans() == 0);
  CHECK(rule.Stalls(20, Pose2{}).empty());
}

TEST_CASE("a stuck robot remembers its target, relative to the robot, for stall_memory_s") {
  ReplanRule rule = AfterFirstDecision();
  rule.Follow(Pose2{3, 1, 0});  // odometry frame
  REQUIRE(rule.Check(6, Pose2{}, 10, false) == ReplanReason::kStuck);
  rule.Decided(ReplanReason::kStuck, 6, Pose2{}, 10);
  // The robot at (1, 1) facing +y: the target lies 2 m to its right.
  const Pose2 robot{1, 1, kPi / 2};
  std::vector<NavStall> stalls = rule.Stalls(66, robot);
  REQUIRE(stalls.size() == 1);
  CHECK(stalls[0].target_ahead == Approx(0).margin(1e-12));
  CHECK(stalls[0].target_left == Approx(-2));
  CHECK(rule.Stalls(66.5, robot).empty());  // more than 60 s ago
}

TEST_CASE("stuck without a target to follow remembers nothing") {
  ReplanRule rule = AfterFirstDecision();
  rule.Follow(std::nullopt);
  REQUIRE(rule.Check(6, Pose2{}, 10, false) == ReplanReason::kStuck);
  CHECK(rule.Stalls(6, Pose2{}).empty());
}

}  // namespace
}  // namespace amloc
