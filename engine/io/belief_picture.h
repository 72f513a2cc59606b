// Pictures of a belief fit for a paper: the map in greys, the (x, y) marginal of
// the belief over it in a perceptual colour ramp (colormap.h) on a log scale with
// its colorbar, axis ticks in metres (the map's world frame), a scale bar, the
// truth and the estimate marked with a legend, and a caption.
#ifndef AMLOC_ENGINE_IO_BELIEF_PICTURE_H_
#define AMLOC_ENGINE_IO_BELIEF_PICTURE_H_

#include <optional>
#include <string>

#include "engine/common/pose.h"
#include "engine/common/status.h"
#include "engine/grid/belief.h"
#include "engine/io/figure.h"
#include "engine/io/map_figure.h"
#include "engine/map/grid_map.h"

namespace amloc {

// How the θ axis is collapsed for each (x, y) cell.
enum class ThetaReduction {
  kMax,  // max over θ: the most likely heading (shows sharp modes)
  kSum,  // Σ over θ: the position marginal
};

struct BeliefPictureOptions {
  ThetaReduction reduction = ThetaReduction::kMax;
  // Pixels per grid cell; 0 picks the largest integer that keeps the longer side
  // of the map within `target_size` (at least 1).
  int scale = 0;
  int target_size = 800;
  // Colour: with v the reduced value of a cell and v_max the largest over the
  // grid, t = 1 + log10(v / v_max) / decades on the ramp (RampColor), so the most
  // likely cell is the darkest; cells `decades` orders of magnitude below it (or
  // zero) show the map's free space, white.
  double decades = 4.0;
  // Poses in the grid (map) frame, metres and radians: a ring with a heading
  // tick, truth in green and estimate in red.
  std::optional<Pose2> truth;
  std::optional<Pose2> estimate;
  std::string caption;  // above the picture, e.g. "update 7 · t = 12.3 s · H = 3.21 nats"
};

inline constexpr Rgb kPictureObstacle{96, 96, 96};  // occupied or unknown cells
inline constexpr Rgb kPictureTruth{0, 170, 0};
inline constexpr Rgb kPictureEstimate{220, 0, 0};

// Returns the picture of `belief` over `map` (and its layout, when asked): one
// `scale` × `scale` block per cell inside margins for the axes, colorbar, legend
// and caption. Cells the map marks not free are grey whatever their belief.
// Errors: belief and map grids of different sizes, a non-positive scale or decade count.
Result<Figure> RenderBeliefPicture(const Belief& belief, const GridMap& map,
                                   const BeliefPictureOptions& options = {},
                                   MapLayout* layout = nullptr);

}  // namespace amloc

#endif  // AMLOC_ENGINE_IO_BELIEF_PICTURE_H_
