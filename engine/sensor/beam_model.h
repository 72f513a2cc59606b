// The beam-mixture likelihood P(s | d) of a range reading s given the expected
// range d (Thrun, Burgard, Fox, "Probabilistic Robotics", §6.3): a Gaussian hit
// around d, an exponential share of short readings (unmodelled obstacles), a
// max-range spike (missed echoes) and a uniform share of random readings.
#ifndef AMLOC_ENGINE_SENSOR_BEAM_MODEL_H_
#define AMLOC_ENGINE_SENSOR_BEAM_MODEL_H_

#include <vector>

#include "engine/sensor/range_binning.h"

namespace amloc {

struct BeamModelParams {
  double hit_sigma = 0.15;    // metres: std. dev. of a correct reading about d
  double short_lambda = 0.5;  // 1/metres: rate of the exponential short readings
  double weight_hit = 0.7;
  double weight_short = 0.1;
  double weight_max = 0.05;
  double weight_random = 0.15;
};

// The table M[s][d] over the bins of a RangeBinning. Every column d sums to 1 over s.
class LikelihoodTable {
 public:
  // Returns the table for `params` (weights are normalised to sum to 1) on `binning`.
  LikelihoodTable(const RangeBinning& binning, const BeamModelParams& params);

  int num_bins() const { return num_bins_; }
  const RangeBinning& binning() const { return binning_; }
  const BeamModelParams& params() const { return params_; }
  // Returns P(s | d).
  double Probability(int s, int d) const { return probability_[s * num_bins_ + d]; }
  // Returns the row ln P(s | ·) over all d, |D| floats: the lookup table of one reading.
  const float* LogRow(int s) const { return log_probability_.data() + s * num_bins_; }
  // Returns P(s | d) for all s, d as a row-major |S| × |D| array.
  const std::vector<double>& probabilities() const { return probability_; }

 private:
  RangeBinning binning_;
  BeamModelParams params_;
  int num_bins_;
  std::vector<double> probability_;
  std::vector<float> log_probability_;
};

// How a raw range reading is used.
enum class ReadingClass { kValid, kNotFinite, kNonPositive, kBeyondMax };

// Returns whether `range` is a reading (in (0, max_range]) or why it is not.
ReadingClass ClassifyReading(double range, const RangeBinning& binning);

}  // namespace amloc

#endif  // AMLOC_ENGINE_SENSOR_BEAM_MODEL_H_
