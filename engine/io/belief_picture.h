// Pictures of a belief in the style of the paper's figures: the (x, y) marginal
// drawn over the map, darker where the robot is more likely to be.
#ifndef AMLOC_ENGINE_IO_BELIEF_PICTURE_H_
#define AMLOC_ENGINE_IO_BELIEF_PICTURE_H_

#include <optional>

#include "engine/common/pose.h"
#include "engine/common/status.h"
#include "engine/grid/belief.h"
#include "engine/io/png_image.h"
#include "engine/map/grid_map.h"

namespace amloc {

// How the θ axis is collapsed for each (x, y) cell.
enum class ThetaReduction {
  kMax,  // max over θ: the most likely heading (shows sharp modes)
  kSum,  // Σ over θ: the position marginal
};

struct BeliefPictureOptions {
  ThetaReduction reduction = ThetaReduction::kMax;
  // Pixels per grid cell; 0 picks the largest integer that keeps the longer image
  // side within `target_size` (at least 1).
  int scale = 0;
  int target_size = 800;
  // Shading: with v the reduced value of a cell and v_max the largest over the
  // grid, darkness = 1 + log10(v / v_max) / decades, clamped to [0, 1], and the
  // grey level is 255·(1 − darkness). The most likely cell is black; a cell
  // `decades` orders of magnitude below it (or zero) is white, so a mode 100×
  // weaker than the peak still shows at half darkness with the default 4.
  double decades = 4.0;
  // Poses in the grid (map) frame, metres and radians: drawn as a circle with a
  // heading tick, truth in green and estimate in red.
  std::optional<Pose2> truth;
  std::optional<Pose2> estimate;
};

inline constexpr Rgb kPictureObstacle{80, 80, 80};  // occupied or unknown cells
inline constexpr Rgb kPictureTruth{0, 170, 0};
inline constexpr Rgb kPictureEstimate{220, 0, 0};

// Returns the picture of `belief` over `map`: one `scale` × `scale` block per
// cell, the top image row showing the highest y. Cells the map marks not free
// are dark grey whatever their belief; free cells are shaded as described in
// BeliefPictureOptions. Errors: belief and map grids of different sizes, a
// non-positive scale or decade count.
Result<RgbImage> RenderBeliefPicture(const Belief& belief, const GridMap& map,
                                     const BeliefPictureOptions& options = {});

// Returns the pixel (column, row) of the centre of the picture block of cell
// (ix, iy) when each cell is `scale` pixels wide and the grid has `ny` rows.
inline void BeliefPicturePixel(int ix, int iy, int ny, int scale, int* px, int* py) {
  *px = ix * scale + scale / 2;
  *py = (ny - 1 - iy) * scale + scale / 2;
}

}  // namespace amloc

#endif  // AMLOC_ENGINE_IO_BELIEF_PICTURE_H_
