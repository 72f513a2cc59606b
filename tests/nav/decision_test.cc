// The choice of eq. 9 in a corridor that is symmetric under a half turn about its
// centre except for one niche: with the belief split between a pose and its
// twin, the chosen target is the one that brings the niche into sonar range.
// After a stall the next decision picks a target away from the stalled one. The
// information rate picks a target that tells the twins apart too, and falls back
// to eq. 9 where no target gains anything; with a horizon of two it keeps the one
// target that decides. Also the mixture E_a[H] against the sampled full-grid
// reference, and its expected entropy after scans at two stops.
#include <catch2/catch.hpp>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "engine/nav/active_navigator.h"
#include "tests/nav/nav_test_world.h"

namespace amloc {
namespace {

// Returns the parameters of the decisions here: targets within 5 m, α = 0.2.
NavParams DecisionParams() {
  NavParams params;
  params.target_reach = 5.0;
  params.alpha = 0.2;
  return params;
}

// Returns the default mixture estimator of `belief`, the twins of `w` (two components).
MixtureScanEntropy TwinEstimator(const test::NicheWorld& w, const Belief& belief) {
  const NavParams params;
  const std::vector<GaussianComponent> mixture = FitGaussianMixture(belief, params.mixture);
  REQUIRE(mixture.size() == 2);
  return MixtureScanEntropy(mixture, *w.model, *w.grid_map, *w.field, OdometryNoise{},
                            params.entropy);
}

// Returns the decision on `belief` in `w` with `params`, after the robot stalled at `stalls`.
NavDecision Decide(const test::NicheWorld& w, const Belief& belief, const NavParams& params,
                   const std::vector<NavStall>& stalls = {}) {
  return DecideTarget(belief, *w.grid_map, *w.field, *w.model, OdometryNoise{}, params, stalls);
}

TEST_CASE("in a symmetric corridor the chosen target leads to the distinguishing niche") {
  const test::NicheWorld w = test::MakeNicheWorld();
  NavParams params = DecisionParams();
  params.entropy_stride = 1;
  const NavDecision d = Decide(w, test::TwinBelief(w), params);
  REQUIRE(d.found);
  REQUIRE(d.mixture.size() == 2);
  // Twin A stands at x = 4 facing +x with the niche (x ∈ [0.8, 2.0], north) 2 m
  // behind it; the twin B's matching spot has no niche. Driving back ~2.5 m lets the
  // sonars tell them apart; driving ahead does not.
  INFO("chosen target " << d.ahead << " ahead, " << d.left
                        << " left; E = " << d.best_expected_entropy);
  CHECK(d.ahead < -1.5);
  CHECK(d.path.size() >= 2);
  // The prior is log 2 between the twins (plus their own spread); going ahead leaves it.
  const TargetGrid& t = d.targets;
  const int c = t.center();
  const float ahead_e = d.expected_entropy[t.Index(c + 12, c)];  // 2.4 m ahead
  const float back_e = d.expected_entropy[t.Index(d.best_ia, d.best_il)];
  CHECK(ahead_e - back_e > 0.5);
}

TEST_CASE("after a stall the next decision picks a target away from the stalled one") {
  const test::NicheWorld w = test::MakeNicheWorld();
  const Belief belief = test::TwinBelief(w);
  const NavParams params = DecisionParams();
  const NavDecision first = Decide(w, belief, params);
  REQUIRE(first.found);
  // The robot stalled on its way, and the belief has not changed: without the
  // stall the same target comes out again.
  const NavDecision same = Decide(w, belief, params);
  CHECK(same.ahead == first.ahead);
  CHECK(same.left == first.left);
  const NavStall stall{first.ahead, first.left};
  const NavDecision next = Decide(w, belief, params, {stall});
  REQUIRE(next.found);
  INFO("first " << first.ahead << ", " << first.left << "; next " << next.ahead << ", "
                << next.left);
  CHECK(std::hypot(next.ahead - first.ahead, next.left - first.left) > params.stall_target_radius);
  REQUIRE(next.path.size() >= 2);
  const TargetIndex end = next.path.back();
  CHECK(next.targets.Ahead(end.ia) == next.ahead);
  CHECK(next.targets.Left(end.il) == next.left);
}

TEST_CASE(
    "the information rate picks the best nats per second, a target that tells the twins apart") {
  const test::NicheWorld w = test::MakeNicheWorld();
  NavParams params = DecisionParams();
  params.criterion = TargetCriterion::kInformationRate;
  const NavDecision d = Decide(w, test::TwinBelief(w), params);
  REQUIRE(d.found);
  CHECK(d.chosen_by == TargetCriterion::kInformationRate);
  // A scan where the robot stands leaves the twins apart by log 2 (the niche is 2 m behind).
  CHECK(d.stay_expected_entropy == Approx(std::log(2.0)).margin(0.05));
  INFO("chosen target " << d.ahead << " ahead, " << d.left << " left; rate " << d.best_rate
                        << " nats/s over " << d.best_travel_s << " s");
  CHECK(d.ahead < -1.0);  // back toward the niche
  CHECK(d.best_travel_s > 0);
  CHECK(d.best_rate > 0);
  // The chosen rate is the largest, and gains at most the log 2 there is to gain.
  const TargetGrid& t = d.targets;
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (std::isfinite(d.rate[i])) CHECK(d.rate[i] <= d.best_rate);
  }
  CHECK(d.best_rate * (params.rate.overhead_s + d.best_travel_s) <= std::log(2.0) + 0.05);
  // The eq. 9 objective of the chosen target is still reported.
  CHECK(d.best_objective ==
        Approx(d.best_expected_entropy + params.alpha * d.best_cost).margin(1e-4));
}

TEST_CASE("with a horizon of two, one target that tells the twins apart beats every pair") {
  const test::NicheWorld w = test::MakeNicheWorld();
  const Belief belief = test::TwinBelief(w);
  NavParams params = DecisionParams();
  params.criterion = TargetCriterion::kInformationRate;
  const NavDecision single = Decide(w, belief, params);
  REQUIRE(single.found);
  CHECK_FALSE(single.then_planned);
  params.rate.horizon = 2;
  const NavDecision d = Decide(w, belief, params);
  REQUIRE(d.found);
  // Two twins hold log 2 to gain, which the niche's scan gains alone; a second
  // target adds a decision's overhead and its leg for nothing.
  INFO("pair planned " << d.then_planned << " then " << d.then_ahead << ", " << d.then_left);
  CHECK_FALSE(d.then_planned);
  CHECK(d.ahead == single.ahead);
  CHECK(d.left == single.left);
  CHECK(d.best_rate == single.best_rate);
}

TEST_CASE("with a horizon of two and no overhead, two scans on the way to the niche win") {
  const test::NicheWorld w = test::MakeNicheWorld();
  const Belief belief = test::TwinBelief(w);
  NavParams params = DecisionParams();
  params.criterion = TargetCriterion::kInformationRate;
  // Decisions cost nothing and the robot drives at 1 m/s: a scan on the way
  // straight ahead is worth a stop of its own.
  params.rate.overhead_s = 0;
  params.rate.cruise_speed = 1.0;
  const NavDecision single = Decide(w, belief, params);
  params.rate.horizon = 2;
  const NavDecision d = Decide(w, belief, params);
  REQUIRE(single.found);
  REQUIRE(d.found);
  INFO("single " << single.ahead << ", " << single.left << " at " << single.best_rate
                 << " nats/s; pair " << d.ahead << ", " << d.left << " then " << d.then_ahead
                 << ", " << d.then_left << " at " << d.best_rate);
  REQUIRE(d.then_planned);
  CHECK(d.chosen_by == TargetCriterion::kInformationRate);
  CHECK(d.best_rate > single.best_rate);
  const double leg = std::hypot(d.then_ahead - d.ahead, d.then_left - d.left);
  CHECK(leg >= params.min_target_distance);
  // The pair's rate: its gain over standing, over the travel to the first target
  // and at least the leg's length at the cruise speed (its turn and occupancy add).
  const MixtureScanEntropy estimator(d.mixture, *w.model, *w.grid_map, *w.field, OdometryNoise{},
                                     params.entropy);
  const double gain = d.stay_expected_entropy -
                      estimator.BetweenAfterScans({{d.ahead, d.left}, {d.then_ahead, d.then_left}});
  CHECK(gain > 0);
  CHECK(d.best_rate <= gain / (d.best_travel_s + leg / params.rate.cruise_speed) + 1e-9);
  // The first target is the pair's, which alone is rated below the pair.
  const TargetGrid& t = d.targets;
  const int ia = t.center() + static_cast<int>(std::lround(d.ahead / t.spacing()));
  const int il = t.center() + static_cast<int>(std::lround(d.left / t.spacing()));
  CHECK(d.rate[t.Index(ia, il)] < d.best_rate);
}

TEST_CASE("the information rate falls back to eq. 9 where no target gains anything") {
  const test::NicheWorld w = test::MakeNicheWorld();
  // One pose, no twin: there is no hypothesis left to tell apart.
  Belief belief = test::TwinBelief(w);
  bool kept = false;
  for (std::size_t i = 0; i < belief.geometry().padded_size(); ++i) {
    if (belief.data()[i] == 0) continue;
    belief.data()[i] = kept ? 0.0f : 1.0f;
    kept = true;
  }
  REQUIRE(kept);
  NavParams params = DecisionParams();
  const NavDecision greedy = Decide(w, belief, params);
  params.criterion = TargetCriterion::kInformationRate;
  const NavDecision d = Decide(w, belief, params);
  REQUIRE(d.found);
  CHECK(d.chosen_by == TargetCriterion::kEntropyPlusCost);
  CHECK(d.ahead == greedy.ahead);
  CHECK(d.left == greedy.left);
}

TEST_CASE("mixture E_a[H] tracks the sampled full-grid estimate") {
  const test::NicheWorld w = test::MakeNicheWorld();
  const Belief belief = test::TwinBelief(w);
  const OdometryNoise noise{};
  const MixtureScanEntropy fast = TwinEstimator(w, belief);
  // Ahead: both twins see plain corridor — the ambiguity stays (≈ log 2 more than
  // back); back: the niche decides.
  double between_ahead, within_ahead, between_back, within_back;
  const double fast_ahead = fast.EvaluateParts(2.4, 0.0, &between_ahead, &within_ahead);
  const double fast_back = fast.EvaluateParts(-2.6, 0.0, &between_back, &within_back);
  INFO("between ahead " << between_ahead << " within " << within_ahead << "; back " << between_back
                        << " within " << within_back);
  const SampledScanEntropy ref_ahead =
      SampleScanEntropy(belief, *w.grid_map, w.model, noise, 2.4, 0.0, 24, 7, 2);
  const SampledScanEntropy ref_back =
      SampleScanEntropy(belief, *w.grid_map, w.model, noise, -2.6, 0.0, 24, 7, 2);
  INFO("mixture ahead " << fast_ahead << " back " << fast_back << "; sampled ahead "
                        << ref_ahead.mean << " ± " << ref_ahead.standard_error << " back "
                        << ref_back.mean << " ± " << ref_back.standard_error);
  CHECK(ref_ahead.samples == 24);
  CHECK(ref_ahead.mean - ref_back.mean > 0.4);  // the reference agrees on the ranking
  CHECK(fast_ahead - fast_back > 0.4);
  // The between-twin part is what matters. The absolute values agree less well
  // here than in the office and the hallways the scan information is calibrated
  // on (docs/evaluation.md §7): in this plain corridor a 2 m scan leaves the
  // position along it free, which a fixed isotropic scan information cannot know.
  CHECK(std::fabs(fast_ahead - ref_ahead.mean) < 2.0);
  CHECK(std::fabs(fast_back - ref_back.mean) < 2.0);
}

TEST_CASE("a scan at each of two stops tells the twins apart where the first alone does not") {
  const test::NicheWorld w = test::MakeNicheWorld();
  const Belief belief = test::TwinBelief(w);
  const MixtureScanEntropy fast = TwinEstimator(w, belief);
  // One stop is the single target's between term, to the bit.
  for (const ScanStop& stop :
       {ScanStop{2.4, 0}, ScanStop{-2.6, 0}, ScanStop{1.2, 0.6}, ScanStop{0, 0}}) {
    double between = 0;
    fast.EvaluateParts(stop.ahead, stop.left, &between, nullptr);
    CHECK(fast.BetweenAfterScans({stop}) == between);
  }
  const double ahead = fast.BetweenAfterScans({{2.4, 0}});
  const double back = fast.BetweenAfterScans({{-2.6, 0}});
  const double ahead_then_back = fast.BetweenAfterScans({{2.4, 0}, {-2.6, 0}});
  const double back_then_ahead = fast.BetweenAfterScans({{-2.6, 0}, {2.4, 0}});
  INFO("ahead " << ahead << ", back " << back << ", ahead then back " << ahead_then_back
                << ", back then ahead " << back_then_ahead);
  CHECK(ahead > std::log(2.0) - 0.1);  // plain corridor: the twins stay
  CHECK(ahead - back > 0.4);           // the niche decides
  // Driving ahead first, then back past the start to the niche, still decides.
  CHECK(ahead - ahead_then_back > 0.4);
  CHECK(ahead_then_back <= back + 0.1);
  CHECK(back_then_ahead <= back + 0.1);
}

}  // namespace
}  // namespace amloc
