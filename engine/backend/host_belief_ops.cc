#include "engine/backend/host_belief_ops.h"

#include <cmath>

namespace amloc {

namespace {

// Returns A_d for one offset (EntropyBackend::RangeHistograms).
std::vector<double> HostRangeHistogram(const Belief& belief, const RangeTable& table, int offset,
                                       int num_bins) {
  const GridGeometry& g = belief.geometry();
  std::vector<double> histogram(num_bins, 0.0);
  for (int it = 0; it < g.ntheta(); ++it) {
    for (int iy = 0; iy < g.ny(); ++iy) {
      for (int ix = 0; ix < g.nx(); ++ix) {
        histogram[table.BinAt(g.Index((it + offset) % g.ntheta(), iy, ix))] +=
            belief.At(it, iy, ix);
      }
    }
  }
  return histogram;
}

// Returns the number of free (x, y) cells of a [y][x] mask.
std::size_t CountFree(const GridGeometry& g, const std::uint8_t* free_mask) {
  std::size_t count = 0;
  for (int iy = 0; iy < g.ny(); ++iy) {
    for (int ix = 0; ix < g.nx(); ++ix) count += free_mask[iy * g.row_stride() + ix] != 0;
  }
  return count;
}

}  // namespace

std::vector<std::vector<double>> HostRangeHistograms(const Belief& belief, const RangeTable& table,
                                                     const std::vector<int>& offsets,
                                                     int num_bins) {
  std::vector<std::vector<double>> histograms;
  for (int offset : offsets) {
    histograms.push_back(HostRangeHistogram(belief, table, offset, num_bins));
  }
  return histograms;
}

double HostExhaustiveExpectedEntropy(const Belief& belief, const RangeTable& table, int offset,
                                     const std::vector<double>& likelihood, int num_bins) {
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

double HostMixUniform(Belief& mixed, double epsilon, const std::uint8_t* free_mask) {
  if (epsilon <= 0) return 1;
  const GridGeometry& g = mixed.geometry();
  const std::size_t free_xy = CountFree(g, free_mask);
  if (free_xy == 0) return 1;
  const double keep = 1 - epsilon;
  const double share = epsilon / (static_cast<double>(free_xy) * g.ntheta());
  double total = 0;
  for (int it = 0; it < g.ntheta(); ++it) {
    for (int iy = 0; iy < g.ny(); ++iy) {
      float* row = mixed.Row(it, iy);
      const std::uint8_t* mask = free_mask + iy * g.row_stride();
      for (int ix = 0; ix < g.nx(); ++ix) {
        row[ix] = static_cast<float>(keep * row[ix] + (mask[ix] ? share : 0.0));
        total += row[ix];
      }
    }
  }
  const float scale = static_cast<float>(1.0 / total);
  for (int it = 0; it < g.ntheta(); ++it) {
    for (int iy = 0; iy < g.ny(); ++iy) {
      float* row = mixed.Row(it, iy);
      for (int ix = 0; ix < g.nx(); ++ix) row[ix] *= scale;
    }
  }
  return total;
}

}  // namespace amloc
