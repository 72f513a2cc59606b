// Sums over a window of belief cells: the mass and moments around a cell (the
// pose estimate's mode window, a disc; a mixture component's fit, a square) and
// the mass near a pose (the success test of a run). One walk over the window,
// bins then rows then columns, so every caller sums in the same order.
#ifndef AMLOC_ENGINE_GRID_BELIEF_WINDOW_H_
#define AMLOC_ENGINE_GRID_BELIEF_WINDOW_H_

#include <Eigen/Core>

#include "engine/common/pose.h"
#include "engine/grid/belief.h"

namespace amloc {

// Which cells of the bounding box a window around a cell keeps.
enum class WindowShape {
  kSquare,  // every cell within ±radius_xy in x and in y
  kDisc,    // only those whose offset from the centre cell is within radius_xy
};

// Unnormalised moments of the cell offsets from a centre cell, weighted by Bel.
struct WindowMoments {
  double mass = 0;                                     // Σ w
  Eigen::Vector3d first = Eigen::Vector3d::Zero();     // Σ w·d
  Eigen::Matrix3d second = Eigen::Matrix3d::Zero();    // Σ w·d·dᵀ

  // Returns the mean offset Σ w·d / Σ w (mass must be positive).
  Eigen::Vector3d Mean() const { return first / mass; }
  // Returns the covariance of the offsets about their mean (mass must be positive).
  Eigen::Matrix3d Covariance() const {
    const Eigen::Vector3d mean = Mean();
    return second / mass - mean * mean.transpose();
  }
};

// Returns the moments of the offsets d = (Δx, Δy, Δθ) of the non-empty cells
// around cell (it, iy, ix): bins within ±radius_theta (at most (ntheta − 1)/2
// each way; Δθ is the signed bin difference times the bin width, so angles
// average on the circle), rows and columns within ±radius_xy (clipped to the
// grid), of `shape`.
WindowMoments MomentsAroundCell(const Belief& belief, int it, int iy, int ix, double radius_xy,
                                double radius_theta, WindowShape shape);

// Returns Σ Bel over the cells whose centre lies within radius_xy of `pose`
// (grid frame) and whose bin centre within radius_theta of its heading.
double MassNearPose(const Belief& belief, const Pose2& pose, double radius_xy,
                    double radius_theta);

}  // namespace amloc

#endif  // AMLOC_ENGINE_GRID_BELIEF_WINDOW_H_
