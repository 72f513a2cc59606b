// Conversions of the sparse belief: to and from a dense array and the sparse
// belief file's data (sparse_belief_io.h).
#include <algorithm>
#include <cmath>
#include <cstring>
#include <string>
#include <vector>

#include "engine/adaptive/sparse_belief.h"
#include "kernels/belief_kernels.h"

namespace amloc {
namespace {

constexpr int kSliceCells = kTileSize * kTileSize;

}  // namespace

Belief AssembleDense(const SparseBeliefData& data, const GridMap& grid_map) {
  const GridGeometry& g = grid_map.geometry;
  Belief dense(g);
  const float rho =
      static_cast<float>(data.remainder_cells > 0 ? data.remainder / data.remainder_cells : 0.0);
  if (rho > 0) {
    for (int it = 0; it < g.ntheta(); ++it) {
      for (int iy = 0; iy < g.ny(); ++iy) {
        float* row = dense.Row(it, iy);
        for (int ix = 0; ix < g.nx(); ++ix) row[ix] = grid_map.IsFree(ix, iy) ? rho : 0.0f;
      }
    }
  }
  const int size = data.tile_size;
  const std::size_t per_slice = static_cast<std::size_t>(size) * size;
  for (std::size_t t = 0; t < data.tiles.size(); ++t) {
    const SparseBeliefData::TileOrigin& origin = data.tiles[t];
    const float* values = data.values.data() + t * per_slice * g.ntheta();
    for (int it = 0; it < g.ntheta(); ++it) {
      for (int y = 0; y < size && origin.iy + y < g.ny(); ++y) {
        const float* src = values + it * per_slice + static_cast<std::size_t>(y) * size;
        float* dst = dense.Row(it, origin.iy + y);
        for (int x = 0; x < size && origin.ix + x < g.nx(); ++x) {
          if (grid_map.IsFree(origin.ix + x, origin.iy + y)) dst[origin.ix + x] += src[x];
        }
      }
    }
  }
  return dense;
}

void SparseBelief::LoadDense(const Belief& dense) {
  const TileLayout& layout = cache_->layout();
  const GridGeometry& g = dense.geometry();
  std::vector<char> used(static_cast<std::size_t>(layout.tiles_x) * layout.tiles_y, 0);
  for (int it = 0; it < g.ntheta(); ++it) {
    for (int iy = 0; iy < g.ny(); ++iy) {
      for (int ix = 0; ix < g.nx(); ++ix) {
        if (dense.At(it, iy, ix) > 0) used[layout.Id(ix / kTileSize, iy / kTileSize)] = 1;
      }
    }
  }
  std::vector<std::int64_t> ids;
  for (std::size_t id = 0; id < used.size(); ++id) {
    if (used[id]) ids.push_back(static_cast<std::int64_t>(id));
  }
  Reset();
  Load(ids, [&](std::int64_t id, Belief& tile) {
    const int x0 = layout.TileX(id) * kTileSize, y0 = layout.TileY(id) * kTileSize;
    for (int it = 0; it < g.ntheta(); ++it) {
      for (int y = 0; y < kTileSize && y0 + y < g.ny(); ++y) {
        for (int x = 0; x < kTileSize && x0 + x < g.nx(); ++x)
          tile.At(it, y, x) = dense.At(it, y0 + y, x0 + x);
      }
    }
  });
  remainder_ = 0;
}

SparseBeliefData SparseBelief::Export() const {
  const TileLayout& layout = cache_->layout();
  const int n = layout.fine.ntheta();
  SparseBeliefData data;
  data.geometry = layout.fine;
  data.tile_size = kTileSize;
  data.remainder = remainder_;
  data.remainder_cells = free_cells_;
  data.values.reserve(tiles_.size() * static_cast<std::size_t>(n) * kSliceCells);
  for (const auto& tile : tiles_) {
    data.tiles.push_back({layout.TileX(tile->id) * kTileSize, layout.TileY(tile->id) * kTileSize});
    for (int it = 0; it < n; ++it) {
      const float* slice = tile->belief.Row(it, 0);
      data.values.insert(data.values.end(), slice, slice + kSliceCells);
    }
  }
  return data;
}

Result<std::vector<std::int64_t>> SparseBelief::TileIdsOf(const SparseBeliefData& data,
                                                          const std::string& file) const {
  const TileLayout& layout = cache_->layout();
  const GridGeometry& g = layout.fine;
  const GridGeometry& d = data.geometry;
  if (data.tile_size != kTileSize || d.nx() != g.nx() || d.ny() != g.ny() ||
      d.ntheta() != g.ntheta() || std::fabs(d.xy_res() - g.xy_res()) > 1e-9 ||
      std::fabs(d.origin_x() - g.origin_x()) > 1e-6 ||
      std::fabs(d.origin_y() - g.origin_y()) > 1e-6) {
    return MakeError(file, 0, "shape",
                     "a sparse belief of " + std::to_string(d.nx()) + " x " +
                         std::to_string(d.ny()) + " x " + std::to_string(d.ntheta()) +
                         " cells in tiles of " + std::to_string(data.tile_size) +
                         " does not fit this grid of " + std::to_string(g.nx()) + " x " +
                         std::to_string(g.ny()) + " x " + std::to_string(g.ntheta()) +
                         " in tiles of " + std::to_string(kTileSize));
  }
  const std::size_t per_tile = static_cast<std::size_t>(g.ntheta()) * kSliceCells;
  if (data.values.size() != data.tiles.size() * per_tile) {
    return MakeError(file, 0, "shape",
                     std::to_string(data.values.size()) + " values for " +
                         std::to_string(data.tiles.size()) + " tiles of " +
                         std::to_string(per_tile) + " cells");
  }
  std::vector<std::int64_t> ids;
  for (const SparseBeliefData::TileOrigin& t : data.tiles) {
    const int tx = t.ix / kTileSize, ty = t.iy / kTileSize;
    if (cache_->FreeCells(tx, ty) == 0) {
      return MakeError(file, 0, "tiles",
                       "the tile at cell (" + std::to_string(t.ix) + ", " + std::to_string(t.iy) +
                           ") has no free cell on this map");
    }
    ids.push_back(layout.Id(tx, ty));
  }
  return ids;
}

Status SparseBelief::Import(const SparseBeliefData& data, const std::string& file) {
  Result<std::vector<std::int64_t>> ids = TileIdsOf(data, file);
  if (!ids.ok()) return ids.error();
  const GridGeometry& g = cache_->layout().fine;
  const std::size_t per_tile = static_cast<std::size_t>(g.ntheta()) * kSliceCells;
  Reset();
  // Every tile has a free cell, so Load fills them all, in the order of `ids`.
  std::size_t next = 0;
  Load(ids.value(), [&](std::int64_t id, Belief& belief) {
    const float* values = data.values.data() + next++ * per_tile;
    const std::uint8_t* free = Find(id)->model->grid_map.free.data();
    for (int it = 0; it < g.ntheta(); ++it) {
      float* slice = belief.Row(it, 0);
      std::memcpy(slice, values + static_cast<std::size_t>(it) * kSliceCells,
                  kSliceCells * sizeof(float));
      // Mass on cells the map does not hold free is dropped, as a motion update would.
      kernels::ApplyMask(slice, free, kSliceCells);
    }
  });
  remainder_ = data.remainder;
  const double total = sparse_mass() + remainder_;
  if (!(total > 0)) return MakeError(file, 0, "data", "the sparse belief holds no mass");
  Renormalize(total);
  return Status();
}

std::vector<double> SparseBelief::SliceMasses() const {
  std::vector<double> masses;
  for (const auto& tile : tiles_)
    masses.insert(masses.end(), tile->slice_mass.begin(), tile->slice_mass.end());
  return masses;
}

Status SparseBelief::Restore(const SparseBeliefData& data, const std::vector<double>& slice_masses,
                             const std::string& file) {
  Result<std::vector<std::int64_t>> ids = TileIdsOf(data, file);
  if (!ids.ok()) return ids.error();
  const int n = cache_->layout().fine.ntheta();
  if (slice_masses.size() != data.tiles.size() * n) {
    return MakeError(file, 0, "slice_masses",
                     "must hold " + std::to_string(n) + " masses for each of the " +
                         std::to_string(data.tiles.size()) + " tiles");
  }
  if (!std::is_sorted(ids.value().begin(), ids.value().end()) ||
      std::adjacent_find(ids.value().begin(), ids.value().end()) != ids.value().end()) {
    return MakeError(file, 0, "tiles", "must be distinct and in the order the tiles were saved");
  }
  Reset();
  Activate(ids.value());
  const std::size_t per_tile = static_cast<std::size_t>(n) * kSliceCells;
  for (std::size_t t = 0; t < tiles_.size(); ++t) {
    Tile& tile = *tiles_[t];
    for (int it = 0; it < n; ++it) {
      std::memcpy(tile.belief.Row(it, 0), data.values.data() + t * per_tile + it * kSliceCells,
                  kSliceCells * sizeof(float));
    }
    tile.slice_mass.assign(slice_masses.begin() + t * n, slice_masses.begin() + (t + 1) * n);
    tile.mass = 0;
    for (double m : tile.slice_mass) tile.mass += m;
  }
  remainder_ = data.remainder;
  return Status();
}

Belief SparseBelief::ToDense() const { return AssembleDense(Export(), cache_->grid_map()); }

}  // namespace amloc
