#include "engine/sim/sim_random.h"

#include <catch2/catch.hpp>
#include <cmath>
#include <vector>

namespace amloc {
namespace {

TEST_CASE("SimRandom repeats for a seed and differs across seeds") {
  SimRandom a(42), b(42), c(43);
  bool all_same = true;
  for (int i = 0; i < 100; ++i) {
    const double x = a.Gaussian(), y = b.Gaussian(), z = c.Gaussian();
    CHECK(x == y);
    all_same = all_same && x == z;
  }
  CHECK_FALSE(all_same);
  // mt19937_64's 10000th output is fixed by the C++ standard.
  std::mt19937_64 engine;
  engine.discard(9999);
  CHECK(engine() == 9981545732273789042ull);
}

TEST_CASE("SimRandom distributions have the right moments") {
  SimRandom rng(7);
  constexpr int kN = 200000;
  double sum = 0, sum2 = 0, usum = 0, esum = 0;
  int below_limit = 0;
  for (int i = 0; i < kN; ++i) {
    const double g = rng.Gaussian(2.0);
    sum += g;
    sum2 += g * g;
    const double u = rng.Uniform();
    REQUIRE(u >= 0.0);
    REQUIRE(u < 1.0);
    usum += u;
    const double e = rng.TruncatedExponential(1.0, 1e9);  // effectively untruncated
    esum += e;
    below_limit += rng.TruncatedExponential(2.0, 0.5) < 0.5;
  }
  CHECK(sum / kN == Approx(0.0).margin(0.03));
  CHECK(std::sqrt(sum2 / kN) == Approx(2.0).epsilon(0.01));
  CHECK(usum / kN == Approx(0.5).margin(0.005));
  CHECK(esum / kN == Approx(1.0).epsilon(0.02));
  CHECK(below_limit == kN);
  for (int i = 0; i < 1000; ++i) CHECK(rng.UniformInt(3) < 3);
}

}  // namespace
}  // namespace amloc
