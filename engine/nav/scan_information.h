// What one full scan tells about the pose, read from the map: the information
// matrix (x, y, θ; grid frame, metres and radians) of a scan at a grid cell,
// from the expected-range tables D and the likelihood table M.
//
// Beam k at cell (it, iy, ix) contributes g_k g_kᵀ. Along each axis a the
// expected bins one cell (or angle bin) either side, d₋ and d₊, are compared
// through the likelihood model itself: g_k,a = ±√(8 H²(d₋, d₊)) / (n·δ_a), with
// H² = 1 − Σ_s √(P(s | d₋) P(s | d₊)) the squared Hellinger distance of the two
// reading distributions, n·δ_a the distance between the two cells and the sign
// that of d₊ − d₋. For a small shift of a Gaussian hit, 8 H² ≈ (Δd / σ)², so g is
// the gradient of the expected range over σ (the Fisher information); the
// random, short and max-range shares of M lower it, and a jump (an edge, a wall
// leaving the cone) saturates at 8 instead of growing with the jump. A beam whose
// bin does not change across the neighbours (max range on both sides, a wall
// parallel to the axis) gives nothing along that axis. A neighbour that is not
// free is replaced by the cell itself (a one-sided difference, n = 1); with
// both neighbours blocked the axis gets nothing from that beam.
#ifndef AMLOC_ENGINE_NAV_SCAN_INFORMATION_H_
#define AMLOC_ENGINE_NAV_SCAN_INFORMATION_H_

#include <Eigen/Core>
#include <vector>

#include "engine/filter/markov_filter.h"

namespace amloc {

class MapScanInformation {
 public:
  // Prepares the information of `model`'s rig over `grid_map` (the table of
  // Bhattacharyya coefficients of M's columns, for at most 256 bins; more are
  // summed on demand). Keeps references to both.
  MapScanInformation(const SensorModel& model, const GridMap& grid_map);

  // Returns the information of a full scan at cell (it, iy, ix): symmetric,
  // positive semi-definite; zero for a cell that is not free or outside.
  Eigen::Matrix3d AtCell(int it, int iy, int ix) const;
  // Returns AtCell of the cell containing the grid-frame pose (x, y, θ).
  Eigen::Matrix3d AtPose(double x, double y, double theta) const;
  // Returns 8 H²(P(· | d0), P(· | d1)) in [0, 8]: the information of telling the
  // two expected bins apart, in units of a unit-σ Gaussian shift.
  double StepInformation(int d0, int d1) const;

 private:
  // Returns Σ_s √(P(s | d0) P(s | d1)), from the table where there is one.
  double Bhattacharyya(int d0, int d1) const;
  // Returns the same sum computed afresh.
  double BhattacharyyaSum(int d0, int d1) const;

  const SensorModel& model_;
  const GridMap& grid_map_;
  int num_bins_ = 0;
  std::vector<double> bhattacharyya_;  // [d0][d1], when num_bins_ ≤ 256
};

}  // namespace amloc

#endif  // AMLOC_ENGINE_NAV_SCAN_INFORMATION_H_
