// The filter a localization run computes in, dense or adaptive as the options
// ask (auto: dense when its grid fits the memory limit, else adaptive).
#ifndef AMLOC_ENGINE_APP_LOCALIZE_FILTER_H_
#define AMLOC_ENGINE_APP_LOCALIZE_FILTER_H_

#include <memory>

#include "engine/adaptive/adaptive_world.h"
#include "engine/app/localize_summary.h"
#include "engine/world/world.h"

namespace amloc {

struct LocalizeFilter {
  World world;  // the fine grid and its sensor model
  std::unique_ptr<MarkovFilter> dense;
  std::unique_ptr<AdaptiveFilter> adaptive;
  CoarseLevel level;               // adaptive only
  BeliefFilter* filter = nullptr;  // whichever of the two is set

  // Returns what the summary says about the representation that ran.
  LocalizeSummary::RepresentationInfo Info() const;
};

// Returns the filter for `rig` on `grid_map` (built for options.representation).
// Auto tells the caller through `progress` when it falls back to adaptive.
Result<LocalizeFilter> BuildLocalizeFilter(std::shared_ptr<const GridMap> grid_map,
                                           const SensorRig& rig, const WorldOptions& options,
                                           const WorldProgress& progress,
                                           const BackendWarning& warn);

}  // namespace amloc

#endif  // AMLOC_ENGINE_APP_LOCALIZE_FILTER_H_
