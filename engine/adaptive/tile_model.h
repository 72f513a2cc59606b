// The fine grid cut into tiles of kTileSize × kTileSize (x, y) cells and every
// heading, and what a tile needs to be updated on its own: its geometry, free
// mask and expected-range tables, cast when the tile is first used and kept in a
// cache of bounded size so a tile that comes back is not cast again.
#ifndef AMLOC_ENGINE_ADAPTIVE_TILE_MODEL_H_
#define AMLOC_ENGINE_ADAPTIVE_TILE_MODEL_H_

#include <cstdint>
#include <list>
#include <memory>
#include <mutex>
#include <unordered_map>
#include <vector>

#include "engine/map/grid_map.h"
#include "engine/sensor/range_table.h"
#include "engine/sensor/sensor_rig.h"

namespace amloc {

// Cells per tile side: a row is 16 floats, one 64-byte line, so a tile slice is
// 1 KiB with no padding.
inline constexpr int kTileSize = 16;

// Which tiles cover the fine grid: tile (tx, ty) holds columns [16·tx, 16·tx + 16)
// and rows [16·ty, 16·ty + 16); cells beyond the grid are never free.
struct TileLayout {
  GridGeometry fine;
  int tiles_x = 0, tiles_y = 0;

  explicit TileLayout(const GridGeometry& geometry = GridGeometry());
  // Returns the id of tile (tx, ty).
  std::int64_t Id(int tx, int ty) const { return static_cast<std::int64_t>(ty) * tiles_x + tx; }
  int TileX(std::int64_t id) const { return static_cast<int>(id % tiles_x); }
  int TileY(std::int64_t id) const { return static_cast<int>(id / tiles_x); }
  bool Contains(int tx, int ty) const { return tx >= 0 && ty >= 0 && tx < tiles_x && ty < tiles_y; }
  // Returns the geometry of tile (tx, ty): 16 × 16 cells of the fine grid, every heading.
  GridGeometry TileGeometry(int tx, int ty) const;
};

// One tile's share of the world: its piece of the grid map (geometry, free mask)
// and its range tables, in the tile's own [θ][y][x] layout.
struct TileModel {
  GridMap grid_map;
  RangeTableSet tables;
  int free_xy = 0;  // free (x, y) cells in the tile
};

// Builds tile models on demand and keeps the most recently used ones within a byte budget.
class TileModelCache {
 public:
  // Tiles of `grid_map` (the fine grid) for `rig`; at most `budget_bytes` of
  // tables are kept for tiles not in use.
  TileModelCache(std::shared_ptr<const GridMap> grid_map, SensorRig rig,
                 std::uint64_t budget_bytes);

  const TileLayout& layout() const { return layout_; }
  const GridMap& grid_map() const { return *grid_map_; }
  // Returns how many free (x, y) cells tile (tx, ty) holds, without casting its tables.
  int FreeCells(int tx, int ty) const { return free_count_[layout_.Id(tx, ty)]; }
  // Returns the models of `ids` (distinct), casting those not cached, in parallel.
  std::vector<std::shared_ptr<const TileModel>> Get(const std::vector<std::int64_t>& ids);
  // Number of tiles whose tables were cast so far.
  std::int64_t casts() const { return casts_; }

 private:
  std::shared_ptr<const TileModel> Build(std::int64_t id) const;
  void Remember(std::int64_t id, std::shared_ptr<const TileModel> model);

  std::shared_ptr<const GridMap> grid_map_;
  SensorRig rig_;
  TileLayout layout_;
  std::vector<int> free_count_;  // per tile id
  std::uint64_t budget_bytes_;
  std::uint64_t cached_bytes_ = 0;
  std::int64_t casts_ = 0;
  std::mutex mutex_;
  // Most recently used first.
  std::list<std::pair<std::int64_t, std::shared_ptr<const TileModel>>> recent_;
  std::unordered_map<std::int64_t, decltype(recent_)::iterator> index_;
};

// Returns the bytes of one tile's tables for `rig` at `ntheta` headings.
std::uint64_t TileTableBytes(const SensorRig& rig, int ntheta);

}  // namespace amloc

#endif  // AMLOC_ENGINE_ADAPTIVE_TILE_MODEL_H_
