#include "engine/nav/path_cost.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <queue>
#include <utility>

namespace amloc {
namespace {

constexpr int kDa[8] = {1, -1, 0, 0, 1, 1, -1, -1};
constexpr int kDl[8] = {0, 0, 1, -1, 1, -1, 1, -1};

// Returns the cost per metre of entering a point of occupancy p (infinite when blocked).
double CostPerMetre(float p, const PathCostParams& params) {
  if (p >= params.blocked_occupancy) return std::numeric_limits<double>::infinity();
  return params.travel_cost_per_m + params.occupancy_cost_per_m * p;
}

double StepLength(int k, double spacing) { return k < 4 ? spacing : spacing * std::sqrt(2.0); }

}  // namespace

std::vector<float> ComputePathCosts(const std::vector<float>& occupancy, const TargetGrid& targets,
                                    const PathCostParams& params) {
  const int n = targets.n();
  std::vector<double> v(targets.size(), std::numeric_limits<double>::infinity());
  using Entry = std::pair<double, std::size_t>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> open;
  const std::size_t origin = targets.Index(targets.center(), targets.center());
  v[origin] = 0;
  open.push({0.0, origin});
  while (!open.empty()) {
    const auto [d, index] = open.top();
    open.pop();
    if (d > v[index]) continue;
    const int ia = static_cast<int>(index % n), il = static_cast<int>(index / n);
    for (int k = 0; k < 8; ++k) {
      const int a = ia + kDa[k], l = il + kDl[k];
      if (a < 0 || l < 0 || a >= n || l >= n) continue;
      const std::size_t next = targets.Index(a, l);
      const double step = StepLength(k, targets.spacing()) * CostPerMetre(occupancy[next], params);
      if (!std::isfinite(step)) continue;
      if (d + step < v[next]) {
        v[next] = d + step;
        open.push({v[next], next});
      }
    }
  }
  std::vector<float> out(v.size());
  for (std::size_t i = 0; i < v.size(); ++i) {
    out[i] = std::isfinite(v[i]) ? static_cast<float>(v[i]) : kUnreachable;
  }
  return out;
}

std::vector<float> ComputePathCostsByValueIteration(const std::vector<float>& occupancy,
                                                    const TargetGrid& targets,
                                                    const PathCostParams& params, double tolerance,
                                                    int* sweeps) {
  const int n = targets.n();
  std::vector<double> v(targets.size(), std::numeric_limits<double>::infinity());
  const std::size_t origin = targets.Index(targets.center(), targets.center());
  v[origin] = 0;
  int count = 0;
  for (;;) {
    ++count;
    double change = 0;
    std::vector<double> next = v;
    for (int il = 0; il < n; ++il) {
      for (int ia = 0; ia < n; ++ia) {
        const std::size_t index = targets.Index(ia, il);
        if (index == origin) continue;
        const double per_m = CostPerMetre(occupancy[index], params);
        if (!std::isfinite(per_m)) continue;
        double best = std::numeric_limits<double>::infinity();
        for (int k = 0; k < 8; ++k) {
          const int a = ia + kDa[k], l = il + kDl[k];
          if (a < 0 || l < 0 || a >= n || l >= n) continue;
          best = std::min(best, v[targets.Index(a, l)] + StepLength(k, targets.spacing()) * per_m);
        }
        if (best < next[index]) {
          change = std::max(change, std::isfinite(next[index]) ? next[index] - best : 1e30);
          next[index] = best;
        }
      }
    }
    v.swap(next);
    if (change <= tolerance) break;
  }
  if (sweeps) *sweeps = count;
  std::vector<float> out(v.size());
  for (std::size_t i = 0; i < v.size(); ++i) {
    out[i] = std::isfinite(v[i]) ? static_cast<float>(v[i]) : kUnreachable;
  }
  return out;
}

std::vector<TargetIndex> HillClimbPath(const std::vector<float>& costs,
                                       const std::vector<float>& occupancy,
                                       const TargetGrid& targets, const PathCostParams& params,
                                       int ia, int il) {
  const int n = targets.n();
  if (ia < 0 || il < 0 || ia >= n || il >= n || !std::isfinite(costs[targets.Index(ia, il)])) {
    return {};
  }
  std::vector<TargetIndex> path{{ia, il}};
  const int c = targets.center();
  while (!(ia == c && il == c)) {
    const double per_m = CostPerMetre(occupancy[targets.Index(ia, il)], params);
    double best = std::numeric_limits<double>::infinity();
    int best_a = -1, best_l = -1;
    for (int k = 0; k < 8; ++k) {
      const int a = ia + kDa[k], l = il + kDl[k];
      if (a < 0 || l < 0 || a >= n || l >= n) continue;
      const double through = costs[targets.Index(a, l)] + StepLength(k, targets.spacing()) * per_m;
      if (through < best) {
        best = through;
        best_a = a;
        best_l = l;
      }
    }
    // v strictly decreases along the descent, so this cannot cycle; guard anyway.
    if (best_a < 0 || path.size() > targets.size()) return {};
    ia = best_a;
    il = best_l;
    path.push_back({ia, il});
  }
  std::reverse(path.begin(), path.end());
  return path;
}

}  // namespace amloc
