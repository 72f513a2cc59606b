#include "engine/sensor/beam_model.h"

#include <algorithm>
#include <cmath>

namespace amloc {
namespace {

// Returns the probability that a Gaussian N(mean, sigma) falls in [lo, hi).
double GaussianMass(double mean, double sigma, double lo, double hi) {
  const double k = 1.0 / (sigma * std::sqrt(2.0));
  return 0.5 * (std::erf((hi - mean) * k) - std::erf((lo - mean) * k));
}

// Returns the probability that an exponential of rate `lambda` falls in [lo, hi).
double ExponentialMass(double lambda, double lo, double hi) {
  return std::exp(-lambda * lo) - std::exp(-lambda * hi);
}

}  // namespace

LikelihoodTable::LikelihoodTable(const RangeBinning& binning, const BeamModelParams& params)
    : binning_(binning), params_(params), num_bins_(binning.num_bins()) {
  const int n = num_bins_;
  const int max_bin = binning.max_bin();
  const double total_weight =
      params.weight_hit + params.weight_short + params.weight_max + params.weight_random;
  const double w_hit = params.weight_hit / total_weight;
  const double w_short = params.weight_short / total_weight;
  const double w_max = params.weight_max / total_weight;
  const double w_random = params.weight_random / total_weight;
  probability_.assign(static_cast<std::size_t>(n) * n, 0.0);
  std::vector<double> hit(n), shorts(n);
  for (int d = 0; d < n; ++d) {
    const double expected = binning.BinCenter(d);
    // Hit: the Gaussian about the expected range over the range bins; with no
    // obstacle in reach (d = max bin) a hit is a max-range reading.
    std::fill(hit.begin(), hit.end(), 0.0);
    if (d == max_bin) {
      hit[max_bin] = 1.0;
    } else {
      double sum = 0;
      for (int s = 0; s < max_bin; ++s) {
        hit[s] = GaussianMass(expected, params.hit_sigma, binning.BinLowerEdge(s),
                              binning.BinLowerEdge(s + 1));
        sum += hit[s];
      }
      for (int s = 0; s < max_bin; ++s) hit[s] /= sum;
    }
    // Short: exponential over [0, expected), the bins in front of the obstacle.
    std::fill(shorts.begin(), shorts.end(), 0.0);
    const int last_short = std::min(binning.BinOf(expected), max_bin - 1);
    double short_sum = 0;
    for (int s = 0; s <= last_short; ++s) {
      shorts[s] = ExponentialMass(params.short_lambda, binning.BinLowerEdge(s),
                                  std::min(binning.BinLowerEdge(s + 1), expected));
      short_sum += shorts[s];
    }
    for (int s = 0; s <= last_short; ++s) shorts[s] = short_sum > 0 ? shorts[s] / short_sum : 0;
    if (short_sum <= 0) shorts[0] = 1.0;  // an obstacle at the sensor: all short mass in bin 0
    for (int s = 0; s < n; ++s) {
      probability_[s * n + d] =
          w_hit * hit[s] + w_short * shorts[s] + w_max * (s == max_bin ? 1.0 : 0.0) + w_random / n;
    }
  }
  log_probability_.resize(probability_.size());
  for (std::size_t i = 0; i < probability_.size(); ++i) {
    log_probability_[i] = static_cast<float>(std::log(probability_[i]));
  }
}

ReadingClass ClassifyReading(double range, const RangeBinning& binning) {
  if (!std::isfinite(range)) return ReadingClass::kNotFinite;
  if (range <= 0) return ReadingClass::kNonPositive;
  if (range > binning.max_range + 1e-9) return ReadingClass::kBeyondMax;
  return ReadingClass::kValid;
}

}  // namespace amloc
