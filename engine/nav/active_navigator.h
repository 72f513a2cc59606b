// One active-navigation decision (paper eq. 9): fit the belief's mixture, compute
// P_occ(a) over the robot-relative target grid (eq. 7), the costs v(a) (eq. 8),
// E_a[H] at the reachable targets, and pick a* with its cost-optimal path: the
// paper's greedy a* = argmin E_a[H] + α·v(a), or the information rate (below).
//
// The information rate: a* = argmax (B_0 − B_a) / (τ + T(a)). B_a is the
// expected entropy over the mixture's components after a scan at a (the
// estimator's `between` term: which hypothesis is true, what success needs),
// B_0 the same for a scan where the robot stands, so B_0 − B_a is the nats a
// target gains over staying; T(a) = the cost-optimal path's length / cruise
// speed + the turn toward a / turn rate + the occupancy part of v(a) times
// seconds_per_occupancy_cost, and τ the seconds a decision costs beyond the
// travel. (The components' own entropy is left out: it grows with
// the distance driven for every target alike.) Eq. 9 adds nats to a cost that
// grows slowly with distance, so it drives far for a small gain and turns round
// for a target behind the robot; the rate weighs what a target gives against
// the time it takes, and where no target gains min_gain
// the choice falls back to eq. 9.
//
// With a horizon of two, a pair of targets (a, b), a scan at each, is rated
// (B_0 − B_ab) / (2τ + T(a) + T(a → b)), T(a → b) for driving straight on from a
// (the leg's length, the turn at a and its occupancy part as above). The target
// chosen is the first of the best pair when that beats every single target: it
// is worth going to a first where b will tell apart what a leaves open.
//
// Stalls: a path planned on P_occ averaged over an uncertain belief can cut a door
// jamb or an alcove corner that the dynamic window then (rightly) refuses to pass.
// A re-plan on the barely changed belief would pick the same target again, so the
// decision after a stall does not choose targets within stall_target_radius of the
// stalled one. (Also raising P_occ where the path was blocked made runs slower.)
#ifndef AMLOC_ENGINE_NAV_ACTIVE_NAVIGATOR_H_
#define AMLOC_ENGINE_NAV_ACTIVE_NAVIGATOR_H_

#include <string>
#include <vector>

#include "engine/common/enum_names.h"
#include "engine/common/status.h"
#include "engine/entropy/gaussian_mixture.h"
#include "engine/filter/markov_filter.h"
#include "engine/nav/occupancy.h"
#include "engine/nav/path_cost.h"
#include "engine/nav/scan_entropy.h"

namespace amloc {

enum class OccupancyMethod { kMixture, kExact };

// The names of each OccupancyMethod, as options and outputs spell them.
inline constexpr EnumName<OccupancyMethod> kOccupancyMethodNames[] = {
    {OccupancyMethod::kMixture, "mixture"}, {OccupancyMethod::kExact, "exact"}};

// Returns "mixture" or "exact".
std::string OccupancyMethodName(OccupancyMethod method);

// Returns the belief's mixture for navigation decisions: up to 12 components,
// from maxima down to 5 % of the peak (the other fields at their defaults).
inline MixtureParams NavigationMixture() {
  MixtureParams mixture;
  mixture.threshold = 0.05;
  mixture.components = 12;
  return mixture;
}

// How a decision picks its target among the candidates (see the top of this file).
enum class TargetCriterion { kEntropyPlusCost, kInformationRate };

// The names of each TargetCriterion, as outputs spell them.
inline constexpr EnumName<TargetCriterion> kTargetCriterionNames[] = {
    {TargetCriterion::kEntropyPlusCost, "entropy_plus_cost"},
    {TargetCriterion::kInformationRate, "information_rate"}};

// Returns "entropy_plus_cost" or "information_rate".
std::string TargetCriterionName(TargetCriterion criterion);

// The time model of the information rate.
struct InformationRateParams {
  double cruise_speed = 0.3;                  // m/s along the path (the window brakes near walls)
  double turn_rate = DegreesToRadians(90.0);  // rad/s
  double overhead_s = 5.0;                    // τ: seconds a decision costs beyond the travel
  // Seconds per unit of v(a)'s occupancy part: the window crawls past walls and
  // stalls at jambs, so a path near obstacles takes longer than its length says.
  double seconds_per_occupancy_cost = 30.0;
  double min_gain = 0.05;  // nats: less counts as no gain
  // Targets planned ahead: 1 rates single targets; 2 also rates each of the
  // first_stops best single targets followed by a second one (a receding
  // horizon: the robot drives to the first and decides again there).
  int horizon = 1;
  int first_stops = 8;
  int second_stride = 2;  // second targets on every second_stride-th candidate each way
};

struct NavParams {
  double target_spacing = 0.2;  // metres between target points
  double target_reach = 12.0;   // targets out to ±reach metres ahead and to the left
  // E_a[H] is evaluated on every `entropy_stride`-th target point each way (the
  // others are left NaN): 3 × 0.2 m = 0.6 m apart by default.
  int entropy_stride = 3;
  double alpha = 1.0;                 // eq. 9: weight of the cost against the entropy
  double min_target_distance = 1.0;   // metres: nearer targets are not chosen
  double max_target_occupancy = 0.5;  // targets more likely blocked are not chosen
  double stall_target_radius = 1.5;   // metres: targets this near a stalled one are not chosen
  OccupancyMethod occupancy_method = OccupancyMethod::kMixture;
  TargetCriterion criterion = TargetCriterion::kEntropyPlusCost;
  InformationRateParams rate;
  OccupancyFieldParams field;
  PathCostParams cost;
  MixtureParams mixture = NavigationMixture();
  ScanEntropyParams entropy;
  SignificantMassParams significant;  // for OccupancyMethod::kExact
};

// A stall: the target the robot was heading for, relative to the robot at the
// time of the decision (metres).
struct NavStall {
  double target_ahead = 0, target_left = 0;
};

// What one decision computed, over the target grid (arrays indexed by TargetGrid::Index).
struct NavDecision {
  TargetGrid targets;
  std::vector<GaussianComponent> mixture;
  std::vector<float> occupancy;         // P_occ(a)
  std::vector<float> cost;              // v(a); kUnreachable where no path exists
  std::vector<float> expected_entropy;  // E_a[H]; NaN where not evaluated
  std::vector<float> objective;         // E_a[H] + α·v(a); NaN where not a candidate
  std::vector<float> rate;              // information rate, nats/s; empty for eq. 9
  bool found = false;                   // a candidate target exists
  TargetCriterion chosen_by = TargetCriterion::kEntropyPlusCost;  // eq. 9 also as the fallback
  int best_ia = 0, best_il = 0;
  double ahead = 0, left = 0;  // the chosen target a*, metres
  double best_expected_entropy = 0, best_cost = 0, best_objective = 0;
  double stay_expected_entropy = 0;         // B_0: a scan where the robot stands (information rate)
  double best_rate = 0, best_travel_s = 0;  // the chosen target's (information rate)
  bool then_planned = false;                // the target is the first of a pair (horizon 2)
  double then_ahead = 0, then_left = 0;     // the pair's second target, metres
  double prior_entropy = 0;                 // the mixture's entropy estimate before moving
  std::vector<TargetIndex> path;            // origin … a*
  int evaluated = 0;                        // targets whose E_a[H] was computed
  double fit_ms = 0, occupancy_ms = 0, cost_ms = 0, entropy_ms = 0, total_ms = 0;
};

// Returns the decision for `belief` over `grid_map` with the sensor `model`, the
// occupancy `field` (built from the same grid map) and the odometry `noise`,
// avoiding the targets of `stalls` (see the top of this file).
NavDecision DecideTarget(const Belief& belief, const GridMap& grid_map, const OccupancyField& field,
                         const SensorModel& model, const OdometryNoise& noise,
                         const NavParams& params, const std::vector<NavStall>& stalls = {});

}  // namespace amloc

#endif  // AMLOC_ENGINE_NAV_ACTIVE_NAVIGATOR_H_
