// Random numbers for the simulator that repeat bit for bit for a seed: a
// std::mt19937_64 engine (its output is fixed by the standard) with the
// distributions written out here (the standard library's are not portable).
#ifndef AMLOC_ENGINE_SIM_SIM_RANDOM_H_
#define AMLOC_ENGINE_SIM_SIM_RANDOM_H_

#include <cstdint>
#include <random>

namespace amloc {

class SimRandom {
 public:
  explicit SimRandom(std::uint64_t seed) : engine_(seed) {}

  // Returns a uniform double in [0, 1) from the top 53 bits of one draw.
  double Uniform() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }
  // Returns a uniform double in [lo, hi).
  double Uniform(double lo, double hi) { return lo + (hi - lo) * Uniform(); }
  // Returns a uniform integer in [0, n) (n > 0), by rejection so it is unbiased.
  std::uint64_t UniformInt(std::uint64_t n);
  // Returns a standard normal deviate (Box–Muller; two uniforms per call).
  double Gaussian();
  // Returns a normal deviate of mean 0 and standard deviation `sigma`.
  double Gaussian(double sigma) { return sigma > 0 ? sigma * Gaussian() : 0.0; }
  // Returns an exponential deviate of rate `lambda` truncated to [0, limit).
  double TruncatedExponential(double lambda, double limit);
  // Returns true with probability p.
  bool Bernoulli(double p) { return Uniform() < p; }

 private:
  std::mt19937_64 engine_;
};

}  // namespace amloc

#endif  // AMLOC_ENGINE_SIM_SIM_RANDOM_H_
