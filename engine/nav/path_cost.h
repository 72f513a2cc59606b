// Costs of reaching every target point and the cost-optimal path (paper eq. 8):
// v(0, 0) = 0 and v(a) = min over the 8 neighbours b of [v(b) + c(a, b)], the
// step cost c(a, b) = |a − b| · (travel_cost_per_m + occupancy_cost_per_m · P_occ(a)).
// With occupancy_cost_per_m = 1/spacing and no travel cost this is the paper's
// v(a) ← P_occ(a) + min_b v(b) for 4-neighbours. The fixed point is computed
// exactly by Dijkstra's algorithm (the costs are non-negative, so it is the
// limit value iteration converges to); hill-climbing down v gives the path.
#ifndef AMLOC_ENGINE_NAV_PATH_COST_H_
#define AMLOC_ENGINE_NAV_PATH_COST_H_

#include <limits>
#include <vector>

#include "engine/nav/occupancy.h"

namespace amloc {

struct PathCostParams {
  double occupancy_cost_per_m = 5.0;  // eq. 8 on a 0.2 m grid: P_occ per point crossed
  double travel_cost_per_m = 0.05;    // a small price of distance, so free space is not free
  // Points with P_occ at or above this are not entered at all (except the origin).
  double blocked_occupancy = 0.9;
};

inline constexpr float kUnreachable = std::numeric_limits<float>::infinity();

// Returns v over `targets` from `occupancy` (P_occ per target point); unreachable
// points hold kUnreachable.
std::vector<float> ComputePathCosts(const std::vector<float>& occupancy, const TargetGrid& targets,
                                    const PathCostParams& params);

// Returns the same fixed point by plain value iteration (sweeps of eq. 8 until
// no value changes by more than `tolerance`): the slow reference for Dijkstra.
// `sweeps` receives the number of sweeps.
std::vector<float> ComputePathCostsByValueIteration(const std::vector<float>& occupancy,
                                                    const TargetGrid& targets,
                                                    const PathCostParams& params, double tolerance,
                                                    int* sweeps);

// One target point on the relative grid.
struct TargetIndex {
  int ia = 0, il = 0;
};

// Returns the path from the origin to (ia, il) found by hill-climbing from the
// target down v (each step to the neighbour b minimising v(b) + c(a, b)), origin
// first; empty when the target is unreachable.
std::vector<TargetIndex> HillClimbPath(const std::vector<float>& costs,
                                       const std::vector<float>& occupancy,
                                       const TargetGrid& targets, const PathCostParams& params,
                                       int ia, int il);

}  // namespace amloc

#endif  // AMLOC_ENGINE_NAV_PATH_COST_H_
