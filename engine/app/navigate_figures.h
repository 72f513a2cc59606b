// The pictures of a navigation run (NavigateOptions::figures_dir): five per
// decision (Bel, P_occ, v, E[H], E[H] + α·v) and the path on the map.
#ifndef AMLOC_ENGINE_APP_NAVIGATE_FIGURES_H_
#define AMLOC_ENGINE_APP_NAVIGATE_FIGURES_H_

#include <string>

#include "engine/app/navigate_records.h"
#include "engine/common/status.h"
#include "engine/grid/belief.h"
#include "engine/io/figure.h"
#include "engine/map/grid_map.h"
#include "engine/nav/active_navigator.h"

namespace amloc {

// Writes `dir`/decision_NN_{belief,pocc,cost,entropy,objective}.<format> of
// decision `index` (1-based), marking the true pose and the estimate (grid frame).
Status WriteDecisionFigures(const std::string& dir, int index, const NavDecision& d,
                            const Belief& belief, const GridMap& grid_map, const Pose2& truth_grid,
                            const Pose2& estimate, FigureFormat format);

// Writes `dir`/path.<format>: the true path, the estimated one from the first
// scan whose mass near the truth reached `success_mass`, and the chosen targets.
Status WritePathFigure(const std::string& dir, const GridMap& grid_map,
                       const NavigateRecords& records, double success_mass, FigureFormat format);

}  // namespace amloc

#endif  // AMLOC_ENGINE_APP_NAVIGATE_FIGURES_H_
