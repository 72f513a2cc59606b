// Building the adaptive filter: the coarse level that fits the memory budget,
// its world (tables cast once), the tiles' cache and the filter over both.
#ifndef AMLOC_ENGINE_ADAPTIVE_ADAPTIVE_WORLD_H_
#define AMLOC_ENGINE_ADAPTIVE_ADAPTIVE_WORLD_H_

#include <cstdint>
#include <memory>

#include "engine/adaptive/adaptive_filter.h"
#include "engine/world/world.h"

namespace amloc {

// The coarse level: cells `xy_factor` fine cells wide and `angle_factor` fine angle bins.
struct CoarseLevel {
  int xy_factor = 1;
  int angle_factor = 1;
};

// How the memory limit is shared: the coarse level, the active tiles, and the
// tables of tiles no longer active (cached in case they come back).
struct AdaptiveBudget {
  std::uint64_t coarse_bytes = 0;
  std::uint64_t tile_bytes = 0;
  std::uint64_t cache_bytes = 0;
};

// Returns the budget of a run under `limit` bytes: half for the coarse level, a
// quarter each for the tiles and the cache.
AdaptiveBudget SplitBudget(std::uint64_t limit);

// Returns the finest coarse level over `fine` whose dense filter for `rig` fits
// `budget_bytes`: xy factors 1, 2, 4, 8, 16, each with the angle factors from it
// to twice it that divide the fine angle count. An error with code
// kRefusedMemory names the coarsest level's need when none fits.
Result<CoarseLevel> ChooseCoarseLevel(const GridGeometry& fine, const SensorRig& rig,
                                      std::uint64_t budget_bytes);

// The adaptive filter and what its run reports.
struct AdaptiveWorld {
  World fine;  // the fine grid and its sensor model (tables planned, not cast)
  CoarseLevel level;
  std::unique_ptr<AdaptiveFilter> filter;
};

// Returns the adaptive filter for `rig` on the fine grid `fine_grid` (built
// with kMaxSparseCells), the coarse level within half of the memory limit.
Result<AdaptiveWorld> BuildAdaptiveWorld(std::shared_ptr<const GridMap> fine_grid,
                                         const SensorRig& rig, const WorldOptions& options,
                                         const WorldProgress& progress, const BackendWarning& warn);

}  // namespace amloc

#endif  // AMLOC_ENGINE_ADAPTIVE_ADAPTIVE_WORLD_H_
