#include "engine/adaptive/adaptive_world.h"

#include <cmath>
#include <cstdio>

#include "engine/common/stopwatch.h"
#include "engine/world/memory_budget.h"

namespace amloc {
namespace {

// Returns the geometry of `level` over `fine` (the same extent, one cell more each way).
GridGeometry CoarseGeometry(const GridGeometry& fine, const CoarseLevel& level) {
  const int c = level.xy_factor;
  return GridGeometry::Create(fine.origin_x(), fine.origin_y(), fine.xy_res() * c,
                              (fine.nx() + c - 1) / c + 1, (fine.ny() + c - 1) / c + 1,
                              fine.ntheta() / level.angle_factor, kMaxSparseCells)
      .value();
}

// Returns `rig` with every mount turned about the robot's centre onto the nearest
// multiple of `bin` radians, so that beams differing by whole coarse bins share one
// range table. The turn (at most half a bin) is within the coarse cell's own
// heading spread.
SensorRig SnapMounts(SensorRig rig, double bin) {
  for (BeamMount& beam : rig.beams) {
    const double turn = std::round(beam.mount.theta / bin) * bin - beam.mount.theta;
    const double c = std::cos(turn), s = std::sin(turn);
    beam.mount = Pose2{c * beam.mount.x - s * beam.mount.y, s * beam.mount.x + c * beam.mount.y,
                       beam.mount.theta + turn};
  }
  return rig;
}

}  // namespace

AdaptiveBudget SplitBudget(std::uint64_t limit) { return {limit / 2, limit / 4, limit / 4}; }

Result<CoarseLevel> ChooseCoarseLevel(const GridGeometry& fine, const SensorRig& rig,
                                      std::uint64_t budget_bytes) {
  const int n = fine.ntheta();
  std::uint64_t coarsest_need = 0;
  CoarseLevel coarsest;
  for (int c : {1, 2, 4, 8, 16}) {
    for (int a = c; a <= 2 * c && a <= n; ++a) {
      if (n % a != 0) continue;
      const CoarseLevel level{c, a};
      const GridGeometry g = CoarseGeometry(fine, level);
      const std::uint64_t need =
          WorldMemoryBytes(g, c > 1 || a > 1 ? SnapMounts(rig, g.theta_res()) : rig);
      if (need <= budget_bytes && static_cast<double>(g.cells()) <= kMaxDenseCells) return level;
      coarsest_need = need;
      coarsest = level;
    }
  }
  char level[96];
  std::snprintf(level, sizeof(level), "%.3g m x %d angles", fine.xy_res() * coarsest.xy_factor,
                n / coarsest.angle_factor);
  return WithCode(
      MakeError("", 0, "grid",
                "even the coarsest level of the adaptive belief (" + std::string(level) +
                    ") needs " + Gib(coarsest_need) + ", over its share of " + Gib(budget_bytes) +
                    " (half of {memory_limit_gb}); a coarser {xy_res} or fewer "
                    "{angles} would fit"),
      ErrorCode::kRefusedMemory);
}

Result<AdaptiveWorld> BuildAdaptiveWorld(std::shared_ptr<const GridMap> fine_grid,
                                         const SensorRig& rig, const WorldOptions& options,
                                         const WorldProgress& progress,
                                         const BackendWarning& warn) {
  const GridGeometry& fine = fine_grid->geometry;
  const double pixel = fine_grid->map->resolution;
  if (fine.xy_res() < pixel * (1 - 1e-9)) {
    char message[160];
    std::snprintf(message, sizeof(message),
                  "%.4g m is finer than the map's pixels (%.4g m): the tiles would repeat them",
                  fine.xy_res(), pixel);
    return MakeError(options.map_path, 0, "xy_res", message);
  }
  const AdaptiveBudget budget = SplitBudget(WorldMemoryLimit(options));
  Result<CoarseLevel> level = ChooseCoarseLevel(fine, rig, budget.coarse_bytes);
  if (!level.ok()) {
    Error error = level.error();
    error.file = options.map_path;
    return error;
  }
  AdaptiveWorld world;
  world.level = level.value();
  // The coarse level: its own grid over the map, a beam model widened by the
  // spread of positions inside a cell, and the dense filter on the chosen backend.
  WorldOptions coarse_options = options;
  coarse_options.representation = Representation::kDense;
  coarse_options.memory_limit_bytes = budget.coarse_bytes;
  std::shared_ptr<const GridMap> coarse_grid = fine_grid;
  SensorRig coarse_rig = rig;
  if (world.level.xy_factor > 1 || world.level.angle_factor > 1) {
    const double cell = fine.xy_res() * world.level.xy_factor;
    coarse_options.xy_res = cell;
    coarse_options.angles = fine.ntheta() / world.level.angle_factor;
    coarse_options.beam_model.hit_sigma =
        std::sqrt(options.beam_model.hit_sigma * options.beam_model.hit_sigma + cell * cell / 6);
    Result<std::shared_ptr<const GridMap>> grid = BuildWorldGrid(fine_grid->map, coarse_options);
    if (!grid.ok()) return grid.error();
    coarse_grid = grid.value();
    coarse_rig = SnapMounts(rig, coarse_grid->geometry.theta_res());
  }
  Result<World> coarse = BuildWorld(coarse_grid, coarse_rig, coarse_options, progress);
  if (!coarse.ok()) return coarse.error();
  std::unique_ptr<MarkovFilter> coarse_filter = MakeFilter(coarse.value(), coarse_options, warn);

  world.fine.map = fine_grid->map;
  world.fine.grid_map = fine_grid;
  world.fine.model = std::make_shared<const SensorModel>(
      SensorModel{rig, std::make_shared<const RangeTableSet>(PlanRangeTables(fine, rig)),
                  LikelihoodTable(rig.binning, options.beam_model)});
  world.fine.model_seconds = coarse.value().model_seconds;
  AdaptiveParams params;
  const std::uint64_t per_tile =
      static_cast<std::uint64_t>(kTileSize) * kTileSize * fine.ntheta() * 2 * sizeof(float) +
      TileTableBytes(rig, fine.ntheta());
  params.max_dense_bytes = budget.tile_bytes;
  params.max_tiles =
      static_cast<std::int64_t>(std::max<std::uint64_t>(1, budget.tile_bytes / per_tile));
  auto cache = std::make_shared<TileModelCache>(fine_grid, rig, budget.cache_bytes);
  world.filter =
      std::make_unique<AdaptiveFilter>(fine_grid, world.fine.model, std::move(coarse_filter),
                                       std::move(cache), options.noise, params);
  return world;
}

}  // namespace amloc
