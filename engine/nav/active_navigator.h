// One active-navigation decision (paper eq. 9): fit the belief's mixture, compute
// P_occ(a) over the robot-relative target grid (eq. 7), the costs v(a) (eq. 8),
// E_a[H] at the reachable targets, and pick a* = argmin E_a[H] + α·v(a) with its
// cost-optimal path.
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
  bool found = false;                   // a candidate target exists
  int best_ia = 0, best_il = 0;
  double ahead = 0, left = 0;  // the chosen target a*, metres
  double best_expected_entropy = 0, best_cost = 0, best_objective = 0;
  double prior_entropy = 0;       // the mixture's entropy estimate before moving
  std::vector<TargetIndex> path;  // origin … a*
  int evaluated = 0;              // targets whose E_a[H] was computed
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
