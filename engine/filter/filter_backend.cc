#include "engine/filter/filter_backend.h"

#include <cmath>

namespace amloc {

std::vector<double> FilterBackend::RangeHistogram(const RangeTable& table, int offset,
                                                  int num_bins) {
  const Belief& belief = GetBelief();
  const GridGeometry& g = belief.geometry();
  std::vector<double> histogram(num_bins, 0.0);
  for (int it = 0; it < g.ntheta(); ++it) {
    for (int iy = 0; iy < g.ny(); ++iy) {
      for (int ix = 0; ix < g.nx(); ++ix) {
        histogram[table.BinAt(g.Index((it + offset) % g.ntheta(), iy, ix))] += belief.At(it, iy, ix);
      }
    }
  }
  return histogram;
}

double FilterBackend::ExhaustiveExpectedEntropy(const RangeTable& table, int offset,
                                                const std::vector<double>& likelihood,
                                                int num_bins) {
  const Belief& belief = GetBelief();
  const GridGeometry& g = belief.geometry();
  const auto each_cell = [&](const auto& body) {
    for (int it = 0; it < g.ntheta(); ++it) {
      for (int iy = 0; iy < g.ny(); ++iy) {
        for (int ix = 0; ix < g.nx(); ++ix) {
          body(static_cast<double>(belief.At(it, iy, ix)),
               table.BinAt(g.Index((it + offset) % g.ntheta(), iy, ix)));
        }
      }
    }
  };
  double total = 0;  // Σ Bel in double: the belief is normalised exactly here
  each_cell([&](double bel, int) { total += bel; });
  if (total <= 0) return 0;
  double expected = 0;
  for (int s = 0; s < num_bins; ++s) {
    // p(s) = Σ_l P(s | l) Bel(l), then H(Bel_s) over Bel_s(l) = P(s | l) Bel(l) / p(s).
    double p_s = 0;
    each_cell([&](double bel, int d) { p_s += likelihood[s * num_bins + d] * bel / total; });
    if (p_s <= 0) continue;
    double h_s = 0;
    each_cell([&](double bel, int d) {
      const double posterior = likelihood[s * num_bins + d] * bel / total / p_s;
      if (posterior > 0) h_s -= posterior * std::log(posterior);
    });
    expected += p_s * h_s;
  }
  return expected;
}

}  // namespace amloc
