#include "engine/sim/sim_random.h"

#include <cmath>
#include <limits>

#include "engine/common/pose.h"

namespace amloc {

std::uint64_t SimRandom::UniformInt(std::uint64_t n) {
  const std::uint64_t limit =
      std::numeric_limits<std::uint64_t>::max() - std::numeric_limits<std::uint64_t>::max() % n;
  while (true) {
    const std::uint64_t v = engine_();
    if (v < limit) return v % n;
  }
}

double SimRandom::Gaussian() {
  const double u1 = 1.0 - Uniform();  // (0, 1]: log is finite
  const double u2 = Uniform();
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(kTwoPi * u2);
}

double SimRandom::TruncatedExponential(double lambda, double limit) {
  if (!(limit > 0)) return 0.0;
  const double u = Uniform();
  if (!(lambda > 0)) return u * limit;
  // Inverse CDF of the exponential conditioned on [0, limit).
  return -std::log1p(-u * -std::expm1(-lambda * limit)) / lambda;
}

}  // namespace amloc
