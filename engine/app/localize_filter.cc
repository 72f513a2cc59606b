#include "engine/app/localize_filter.h"

#include <utility>

namespace amloc {

LocalizeSummary::RepresentationInfo LocalizeFilter::Info() const {
  LocalizeSummary::RepresentationInfo info;
  info.name = filter->Representation();
  if (!adaptive) return info;
  const GridGeometry& coarse = adaptive->coarse().grid_map().geometry;
  info.coarse_xy_res_m = coarse.xy_res();
  info.coarse_angles = coarse.ntheta();
  info.handoffs = adaptive->handoffs();
  info.respreads = adaptive->respreads();
  info.peak_tiles = adaptive->peak_tiles();
  info.tiles_cast = adaptive->sparse_casts();
  return info;
}

Result<LocalizeFilter> BuildLocalizeFilter(std::shared_ptr<const GridMap> grid_map,
                                           const SensorRig& rig, const WorldOptions& options,
                                           const WorldProgress& progress,
                                           const BackendWarning& warn) {
  LocalizeFilter run;
  if (options.representation != Representation::kAdaptive) {
    Result<World> world = BuildWorld(grid_map, rig, options, progress);
    if (world.ok()) {
      run.world = std::move(world).value();
      run.dense = MakeFilter(run.world, options, warn);
      run.filter = run.dense.get();
      return run;
    }
    if (options.representation == Representation::kDense ||
        world.error().code != ErrorCode::kRefusedMemory)
      return world.error();
    if (progress) progress("the dense grid does not fit (" + world.error().message + "); adaptive");
  }
  Result<AdaptiveWorld> adaptive = BuildAdaptiveWorld(grid_map, rig, options, progress, warn);
  if (!adaptive.ok()) return adaptive.error();
  run.world = std::move(adaptive.value().fine);
  run.level = adaptive.value().level;
  run.adaptive = std::move(adaptive.value().filter);
  run.filter = run.adaptive.get();
  return run;
}

}  // namespace amloc
