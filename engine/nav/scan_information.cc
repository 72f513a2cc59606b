#include "engine/nav/scan_information.h"

#include <algorithm>
#include <cmath>

namespace amloc {
namespace {

constexpr int kMaxTabulatedBins = 256;

}  // namespace

MapScanInformation::MapScanInformation(const SensorModel& model, const GridMap& grid_map)
    : model_(model), grid_map_(grid_map), num_bins_(model.likelihood.num_bins()) {
  if (num_bins_ > kMaxTabulatedBins) return;
  const std::size_t n = static_cast<std::size_t>(num_bins_);
  bhattacharyya_.assign(n * n, 0.0);
  for (int d0 = 0; d0 < num_bins_; ++d0) {
    for (int d1 = d0; d1 < num_bins_; ++d1) {
      bhattacharyya_[d0 * n + d1] = bhattacharyya_[d1 * n + d0] = BhattacharyyaSum(d0, d1);
    }
  }
}

double MapScanInformation::BhattacharyyaSum(int d0, int d1) const {
  double bc = 0;
  for (int s = 0; s < num_bins_; ++s) {
    bc += std::sqrt(model_.likelihood.Probability(s, d0) * model_.likelihood.Probability(s, d1));
  }
  return bc;
}

double MapScanInformation::Bhattacharyya(int d0, int d1) const {
  if (bhattacharyya_.empty()) return BhattacharyyaSum(d0, d1);
  return bhattacharyya_[static_cast<std::size_t>(d0) * num_bins_ + d1];
}

double MapScanInformation::StepInformation(int d0, int d1) const {
  if (d0 == d1) return 0;
  return 8 * std::clamp(1 - Bhattacharyya(d0, d1), 0.0, 1.0);
}

Eigen::Matrix3d MapScanInformation::AtCell(int it, int iy, int ix) const {
  Eigen::Matrix3d information = Eigen::Matrix3d::Zero();
  if (!grid_map_.IsFree(ix, iy)) return information;
  const GridGeometry& g = grid_map_.geometry;
  const RangeTableSet& tables = *model_.tables;
  const int nt = g.ntheta();
  it = ((it % nt) + nt) % nt;
  const bool free_x[2] = {grid_map_.IsFree(ix - 1, iy), grid_map_.IsFree(ix + 1, iy)};
  const bool free_y[2] = {grid_map_.IsFree(ix, iy - 1), grid_map_.IsFree(ix, iy + 1)};
  const int beams = static_cast<int>(model_.rig.beams.size());
  for (int k = 0; k < beams; ++k) {
    const int d = tables.ExpectedBin(k, it, iy, ix);
    // One axis: the bins either side (the cell itself where a side is blocked).
    const auto component = [&](bool free_minus, bool free_plus, int d_minus, int d_plus,
                               double step) {
      if (!free_minus && !free_plus) return 0.0;
      const int lo = free_minus ? d_minus : d;
      const int hi = free_plus ? d_plus : d;
      const int steps = (free_minus ? 1 : 0) + (free_plus ? 1 : 0);
      const double f = StepInformation(lo, hi);
      if (!(f > 0)) return 0.0;
      return (hi > lo ? 1.0 : -1.0) * std::sqrt(f) / (steps * step);
    };
    const Eigen::Vector3d gradient(
        component(free_x[0], free_x[1], free_x[0] ? tables.ExpectedBin(k, it, iy, ix - 1) : d,
                  free_x[1] ? tables.ExpectedBin(k, it, iy, ix + 1) : d, g.xy_res()),
        component(free_y[0], free_y[1], free_y[0] ? tables.ExpectedBin(k, it, iy - 1, ix) : d,
                  free_y[1] ? tables.ExpectedBin(k, it, iy + 1, ix) : d, g.xy_res()),
        component(true, true, tables.ExpectedBin(k, (it + nt - 1) % nt, iy, ix),
                  tables.ExpectedBin(k, (it + 1) % nt, iy, ix), g.theta_res()));
    information += gradient * gradient.transpose();
  }
  return information;
}

Eigen::Matrix3d MapScanInformation::AtPose(double x, double y, double theta) const {
  const GridGeometry& g = grid_map_.geometry;
  const int ix = g.ColumnOf(x), iy = g.RowOf(y);
  if (ix < 0 || iy < 0) return Eigen::Matrix3d::Zero();
  return AtCell(g.BinOf(theta), iy, ix);
}

}  // namespace amloc
