// Summaries of beliefs that tests compare: mass, moments and relative difference.
#ifndef AMLOC_TESTS_SUPPORT_BELIEF_STATS_H_
#define AMLOC_TESTS_SUPPORT_BELIEF_STATS_H_

#include "engine/grid/belief.h"

namespace amloc::test {

// Returns max |a − b| over real cells divided by max |a| (0 when both are zero).
double MaxRelativeDifference(const Belief& a, const Belief& b);

// Returns Σ Bel over the real cells, in double.
double Mass(const Belief& b);

// Mass-weighted moments of a belief: means and variances in cells / bins. θ is
// measured as the signed bin offset from `theta_ref` on the circle.
struct Moments {
  double mean_x = 0, mean_y = 0, mean_t = 0;
  double var_x = 0, var_y = 0, var_t = 0;
};
Moments ComputeMoments(const Belief& b, int theta_ref = 0);

}  // namespace amloc::test

#endif  // AMLOC_TESTS_SUPPORT_BELIEF_STATS_H_
