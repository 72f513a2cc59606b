// Range bins shared by measured ranges s and expected ranges d: bins
// 0 … n−2 cover [k·w, (k+1)·w) up to the sensor's maximum range, and the last
// bin n−1 stands for "nothing within maximum range" (a max-range reading, or no
// obstacle in reach).
#ifndef AMLOC_ENGINE_SENSOR_RANGE_BINNING_H_
#define AMLOC_ENGINE_SENSOR_RANGE_BINNING_H_

#include <algorithm>
#include <cmath>

namespace amloc {

struct RangeBinning {
  double bin_width = 0.1;  // metres
  double max_range = 6.5;  // metres

  // Number of bins, the max-range bin included.
  int num_bins() const { return static_cast<int>(std::ceil(max_range / bin_width - 1e-9)) + 1; }
  int max_bin() const { return num_bins() - 1; }
  // Returns the bin of a range in [0, ∞); ranges at or beyond max_range map to max_bin().
  int BinOf(double range) const {
    if (range >= max_range) return max_bin();
    return std::min(static_cast<int>(range / bin_width), max_bin() - 1);
  }
  // Returns the range at the centre of bin k (max_range for the max-range bin).
  double BinCenter(int k) const {
    return k >= max_bin() ? max_range : std::min((k + 0.5) * bin_width, max_range);
  }
  // Returns the lower edge of bin k (bin edges, for export).
  double BinLowerEdge(int k) const { return std::min(k * bin_width, max_range); }
};

}  // namespace amloc

#endif  // AMLOC_ENGINE_SENSOR_RANGE_BINNING_H_
