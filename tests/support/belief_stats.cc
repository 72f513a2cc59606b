#include "tests/support/belief_stats.h"

#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>

namespace amloc::test {

double MaxRelativeDifference(const Belief& a, const Belief& b) {
  const GridGeometry& g = a.geometry();
  REQUIRE(g.padded_size() == b.geometry().padded_size());
  double max_value = 0, max_diff = 0;
  for (int it = 0; it < g.ntheta(); ++it) {
    for (int iy = 0; iy < g.ny(); ++iy) {
      for (int ix = 0; ix < g.nx(); ++ix) {
        max_value = std::max(max_value, static_cast<double>(std::fabs(a.At(it, iy, ix))));
        max_diff =
            std::max(max_diff, std::fabs(static_cast<double>(a.At(it, iy, ix)) - b.At(it, iy, ix)));
      }
    }
  }
  return max_value > 0 ? max_diff / max_value : max_diff;
}

double Mass(const Belief& b) {
  const GridGeometry& g = b.geometry();
  double total = 0;
  for (int it = 0; it < g.ntheta(); ++it) {
    for (int iy = 0; iy < g.ny(); ++iy) {
      for (int ix = 0; ix < g.nx(); ++ix) total += b.At(it, iy, ix);
    }
  }
  return total;
}

Moments ComputeMoments(const Belief& b, int theta_ref) {
  const GridGeometry& g = b.geometry();
  const int n = g.ntheta();
  double m = 0, sx = 0, sy = 0, st = 0, sxx = 0, syy = 0, stt = 0;
  for (int it = 0; it < n; ++it) {
    int dt = ((it - theta_ref) % n + n) % n;
    if (dt > n / 2) dt -= n;
    for (int iy = 0; iy < g.ny(); ++iy) {
      for (int ix = 0; ix < g.nx(); ++ix) {
        const double w = b.At(it, iy, ix);
        m += w;
        sx += w * ix;
        sy += w * iy;
        st += w * dt;
        sxx += w * ix * ix;
        syy += w * iy * iy;
        stt += w * dt * dt;
      }
    }
  }
  Moments out;
  out.mean_x = sx / m;
  out.mean_y = sy / m;
  out.mean_t = st / m;
  out.var_x = sxx / m - out.mean_x * out.mean_x;
  out.var_y = syy / m - out.mean_y * out.mean_y;
  out.var_t = stt / m - out.mean_t * out.mean_t;
  return out;
}

}  // namespace amloc::test
