// Target points relative to the robot and their expected occupancy (paper eq. 7):
// P_occ(a) = Σ_l Bel(l) P_occ(f_a(l)), with f_a(l) the point `a` (ahead, left) of
// a robot at l. Two ways: `exact` over the significant cells of the belief, and
// `mixture` over a few deterministic points of each Gaussian of the belief's
// mixture (FitGaussianMixture), the fast one.
#ifndef AMLOC_ENGINE_NAV_OCCUPANCY_H_
#define AMLOC_ENGINE_NAV_OCCUPANCY_H_

#include <cstddef>
#include <vector>

#include "engine/common/pose.h"
#include "engine/entropy/gaussian_mixture.h"
#include "engine/grid/belief.h"
#include "engine/map/grid_map.h"

namespace amloc {

// The robot-relative grid of target points a = (ahead, left): n × n points
// `spacing` metres apart, centred on the robot (n = 2·round(reach/spacing) + 1).
// Point (ia, il) lies Ahead(ia) metres ahead and Left(il) metres to the left;
// arrays over the grid are indexed Index(ia, il) = il·n + ia.
class TargetGrid {
 public:
  TargetGrid() = default;
  // A grid of points `spacing` apart out to ±`reach` metres (at least one point each side).
  TargetGrid(double spacing, double reach);

  int n() const { return n_; }
  int center() const { return center_; }
  double spacing() const { return spacing_; }
  std::size_t size() const { return static_cast<std::size_t>(n_) * n_; }
  std::size_t Index(int ia, int il) const { return static_cast<std::size_t>(il) * n_ + ia; }
  double Ahead(int ia) const { return (ia - center_) * spacing_; }
  double Left(int il) const { return (il - center_) * spacing_; }

 private:
  int n_ = 1, center_ = 0;
  double spacing_ = 0.2;
};

// How a map point's occupancy is derived from the grid map for a round robot.
struct OccupancyFieldParams {
  // A point is occupied (1) when a disc of this radius around it meets a non-free
  // cell: the robot's radius less some slack for the grid's discretisation.
  double blocked_radius = 0.2;
  // Occupancy falls linearly from 1 at blocked_radius to 0 at blocked_radius + ramp.
  double ramp = 0.15;
};

// P_occ of every point of the grid's (x, y) plane (grid frame): per cell, from
// the distance c between its centre and the nearest non-free cell's centre less
// half a cell: 1 when c < blocked_radius, 0 beyond blocked_radius + ramp, linear
// between. Non-free cells and points outside the grid are 1.
class OccupancyField {
 public:
  OccupancyField() = default;
  // Returns the field of `grid_map`.
  OccupancyField(const GridMap& grid_map, const OccupancyFieldParams& params);

  // Returns P_occ at the grid-frame point (x, y): the value of the cell containing it.
  float At(double x, double y) const {
    const double fx = (x - origin_x_) * inv_res_, fy = (y - origin_y_) * inv_res_;
    if (!(fx >= 0 && fy >= 0 && fx < nx_ && fy < ny_)) return 1.0f;
    return values_[static_cast<std::size_t>(fy) * nx_ + static_cast<std::size_t>(fx)];
  }
  // Returns P_occ of cell (ix, iy) (1 outside).
  float Cell(int ix, int iy) const {
    if (ix < 0 || iy < 0 || ix >= nx_ || iy >= ny_) return 1.0f;
    return values_[static_cast<std::size_t>(iy) * nx_ + ix];
  }
  int nx() const { return nx_; }
  int ny() const { return ny_; }

 private:
  int nx_ = 0, ny_ = 0;
  double origin_x_ = 0, origin_y_ = 0, inv_res_ = 1;
  std::vector<float> values_;  // [y][x], unpadded
};

// One weighted robot pose (grid frame): a belief cell or a mixture point.
struct WeightedPose {
  double x = 0, y = 0, theta = 0;
  double weight = 0;
  int component = 0;  // which mixture component it stands for (0 for belief cells)
};

// Which cells of a belief count as its significant mass.
struct SignificantMassParams {
  double min_relative = 1e-4;      // cells below this fraction of the largest are dropped
  double mass_fraction = 0.999;    // then the strongest cells covering this share of the rest
  std::size_t max_cells = 200000;  // and at most this many
};

// Returns the significant cells of `belief` (cell centres, bin centres) with
// their weights renormalised to sum to 1: the cells ≥ min_relative·max, strongest
// first, until they cover mass_fraction of the belief or max_cells are taken;
// ties in index order. Empty for an all-zero belief.
std::vector<WeightedPose> SignificantBeliefPoses(const Belief& belief,
                                                 const SignificantMassParams& params);

// Returns deterministic points standing for each component of `mixture`: with
// `unscented`, its mean (weight 1/4) and the six points mean ± 2·(columns of the
// Cholesky factor of its covariance) (weight 1/8 each), else the mean alone;
// each component's points share its mixture weight.
std::vector<WeightedPose> MixturePoses(const std::vector<GaussianComponent>& mixture,
                                       bool unscented);

// Returns P_occ(a) (eq. 7) for every target of `targets` over the weighted
// poses: Σ_j w_j P_occ(f_a(l_j)) / Σ_j w_j, in parallel over target rows.
std::vector<float> ExpectedOccupancy(const std::vector<WeightedPose>& poses,
                                     const OccupancyField& field, const TargetGrid& targets);

// Returns the grid-frame point `a` = (ahead, left) of a robot at `pose`.
inline void TargetPoint(const WeightedPose& pose, double ahead, double left, double* x, double* y) {
  const double c = std::cos(pose.theta), s = std::sin(pose.theta);
  *x = pose.x + c * ahead - s * left;
  *y = pose.y + s * ahead + c * left;
}

}  // namespace amloc

#endif  // AMLOC_ENGINE_NAV_OCCUPANCY_H_
