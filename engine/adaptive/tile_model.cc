#include "engine/adaptive/tile_model.h"

#include <tbb/parallel_for.h>

#include <algorithm>

namespace amloc {

TileLayout::TileLayout(const GridGeometry& geometry)
    : fine(geometry),
      tiles_x((geometry.nx() + kTileSize - 1) / kTileSize),
      tiles_y((geometry.ny() + kTileSize - 1) / kTileSize) {}

GridGeometry TileLayout::TileGeometry(int tx, int ty) const {
  return GridGeometry::Create(fine.origin_x() + tx * kTileSize * fine.xy_res(),
                              fine.origin_y() + ty * kTileSize * fine.xy_res(), fine.xy_res(),
                              kTileSize, kTileSize, fine.ntheta())
      .value();
}

std::uint64_t TileTableBytes(const SensorRig& rig, int ntheta) {
  const GridGeometry g = GridGeometry::Create(0, 0, 1, kTileSize, kTileSize, ntheta).value();
  const RangeTableSet plan = PlanRangeTables(g, rig);
  return g.padded_size() * plan.tables.size() * BytesPerBin(rig.binning);
}

TileModelCache::TileModelCache(std::shared_ptr<const GridMap> grid_map, SensorRig rig,
                               std::uint64_t budget_bytes)
    : grid_map_(std::move(grid_map)),
      rig_(std::move(rig)),
      layout_(grid_map_->geometry),
      free_count_(static_cast<std::size_t>(layout_.tiles_x) * layout_.tiles_y, 0),
      budget_bytes_(budget_bytes) {
  const GridGeometry& g = grid_map_->geometry;
  for (int iy = 0; iy < g.ny(); ++iy) {
    for (int ix = 0; ix < g.nx(); ++ix) {
      if (grid_map_->IsFree(ix, iy)) ++free_count_[layout_.Id(ix / kTileSize, iy / kTileSize)];
    }
  }
}

std::shared_ptr<const TileModel> TileModelCache::Build(std::int64_t id) const {
  const int tx = layout_.TileX(id), ty = layout_.TileY(id);
  auto model = std::make_shared<TileModel>();
  GridMap& tile = model->grid_map;
  tile.geometry = layout_.TileGeometry(tx, ty);
  tile.map = grid_map_->map;
  tile.map_to_world = grid_map_->map_to_world;
  tile.free = AlignedBuffer<std::uint8_t>(static_cast<std::size_t>(kTileSize) * kTileSize);
  for (int y = 0; y < kTileSize; ++y) {
    for (int x = 0; x < kTileSize; ++x) {
      const bool free = grid_map_->IsFree(tx * kTileSize + x, ty * kTileSize + y);
      tile.free[y * kTileSize + x] = free ? 1 : 0;
      tile.free_cells += free ? 1 : 0;
    }
  }
  model->free_xy = static_cast<int>(tile.free_cells);
  model->tables =
      BuildWindowRangeTables(*grid_map_, rig_, tile.geometry, tx * kTileSize, ty * kTileSize);
  return model;
}

void TileModelCache::Remember(std::int64_t id, std::shared_ptr<const TileModel> model) {
  const std::uint64_t bytes = TileTableBytes(rig_, layout_.fine.ntheta());
  recent_.emplace_front(id, std::move(model));
  index_[id] = recent_.begin();
  cached_bytes_ += bytes;
  // Models still in use elsewhere stay alive through their shared_ptr.
  while (cached_bytes_ > budget_bytes_ && recent_.size() > 1) {
    index_.erase(recent_.back().first);
    recent_.pop_back();
    cached_bytes_ -= bytes;
  }
}

std::vector<std::shared_ptr<const TileModel>> TileModelCache::Get(
    const std::vector<std::int64_t>& ids) {
  std::vector<std::shared_ptr<const TileModel>> models(ids.size());
  std::vector<std::size_t> missing;
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    for (std::size_t i = 0; i < ids.size(); ++i) {
      const auto found = index_.find(ids[i]);
      if (found == index_.end()) {
        missing.push_back(i);
        continue;
      }
      recent_.splice(recent_.begin(), recent_, found->second);
      models[i] = found->second->second;
    }
  }
  tbb::parallel_for(std::size_t{0}, missing.size(),
                    [&](std::size_t m) { models[missing[m]] = Build(ids[missing[m]]); });
  const std::lock_guard<std::mutex> lock(mutex_);
  for (std::size_t m : missing) {
    Remember(ids[m], models[m]);
    ++casts_;
  }
  return models;
}

}  // namespace amloc
