// Figures of an active-navigation decision in the style of the paper's Figs.
// 3–13: a field over the robot-relative target grid (P_occ, v, E_a[H], E_a[H] +
// α·v), the robot at the centre, "ahead" pointing up and "left" to the left; and
// the robot's path over the map (Fig. 2). Both on map_figure.h's frame.
#ifndef AMLOC_ENGINE_NAV_NAV_PICTURES_H_
#define AMLOC_ENGINE_NAV_NAV_PICTURES_H_

#include <optional>
#include <string>
#include <vector>

#include "engine/common/status.h"
#include "engine/io/figure.h"
#include "engine/map/grid_map.h"
#include "engine/nav/active_navigator.h"

namespace amloc {

// Returns the figure of `values` over the decision's target grid, in the robot's
// frame with metres on the axes (ahead up, the robot's right to the right): the
// values on the colour ramp (colormap.h) from the smallest finite one to the
// largest with a colorbar named `label`, cells without a finite value light
// grey-blue; the robot (origin) as a red ring with a heading tick, the chosen
// target and its path in green when `mark_choice`. 4 pixels per target point.
Figure RenderTargetField(const NavDecision& decision, const std::vector<float>& values,
                         bool mark_choice, const std::string& label);

// A point of a path drawn over the map (grid frame).
struct PathPoint {
  double x = 0, y = 0;
};

// A decision drawn over the map: where the robot was and the target it chose.
struct NavTargetMark {
  PathPoint from, target;
};

// Returns the figure of a run over the map (map_figure.h: world metres, scale
// bar): the true path in green, the estimated path in red from scan
// `localized_from` on (where the belief had localized; none when it never did),
// and each decision's target, numbered in order, joined to where it was chosen.
// The map's longer side is near 800 pixels.
Figure RenderPathOnMap(const GridMap& grid_map, const std::vector<PathPoint>& truth,
                       const std::vector<PathPoint>& estimate,
                       std::optional<std::size_t> localized_from,
                       const std::vector<NavTargetMark>& targets);

}  // namespace amloc

#endif  // AMLOC_ENGINE_NAV_NAV_PICTURES_H_
