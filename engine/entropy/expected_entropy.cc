#include "engine/entropy/expected_entropy.h"

#include <cmath>

namespace amloc {

std::string EntropyMethodName(EntropyMethod method) { return NameOf(method, kEntropyMethodNames); }

double MutualInformation(const std::vector<double>& mass_per_bin,
                         const LikelihoodTable& likelihood) {
  const int n = likelihood.num_bins();
  double reading_entropy = 0;  // H(S), S ~ Σ_d M[·][d] A_d
  for (int s = 0; s < n; ++s) {
    double p = 0;
    for (int d = 0; d < n; ++d) p += likelihood.Probability(s, d) * mass_per_bin[d];
    if (p > 0) reading_entropy -= p * std::log(p);
  }
  double noise_entropy = 0;  // Σ_d A_d H(M[·][d])
  for (int d = 0; d < n; ++d) {
    if (mass_per_bin[d] == 0) continue;
    double h = 0;
    for (int s = 0; s < n; ++s) {
      const double p = likelihood.Probability(s, d);
      if (p > 0) h -= p * std::log(p);
    }
    noise_entropy += mass_per_bin[d] * h;
  }
  return reading_entropy - noise_entropy;
}

}  // namespace amloc
