// Sparse beliefs on disk, what an adaptive run saves (docs/model.md §3): the
// belief S + r·U of the adaptive representation, S in tiles of 16 × 16 cells ×
// every heading where the mass is, r spread evenly over every free cell.
// `b.npy` holds the tiles, float32 of shape (T, nθ, 16, 16) in C order, so
// numpy.load opens it as is; `b.json` (same stem) holds the grid and where
// each tile lies:
//
//   {"format": "amloc-sparse-belief", "version": 2, "array": "b.npy",
//    "dtype": "float32", "shape": [T, nθ, 16, 16], "tile_size": 16,
//    "tiles": [[ix0, iy0], …] (the first cell of tile t), "remainder": r,
//    "remainder_cells": free cells × nθ, the grid fields of a dense belief
//    (origin_x_m … theta_res_rad, frame, angle_convention), "map_to_world",
//    "map_file", "total_mass": Σ S + r, "extra": {…}}
//
// Cell (it, iy, ix) of the grid holds the value of the tile covering it (0 where
// none does) plus r / remainder_cells if the cell is free on the map.
#ifndef AMLOC_ENGINE_IO_SPARSE_BELIEF_IO_H_
#define AMLOC_ENGINE_IO_SPARSE_BELIEF_IO_H_

#include <string>
#include <vector>

#include "engine/common/status.h"
#include "engine/grid/grid_geometry.h"
#include "engine/io/belief_io.h"

namespace amloc {

// A sparse belief as the file holds it.
struct SparseBeliefData {
  GridGeometry geometry;  // the fine grid, up to kMaxSparseCells
  int tile_size = 16;
  struct TileOrigin {
    int ix = 0, iy = 0;  // the tile's first cell
  };
  std::vector<TileOrigin> tiles;
  // tiles.size() × nθ × tile_size × tile_size values, tile by tile, [θ][y][x] in each.
  std::vector<float> values;
  double remainder = 0;        // r, the mass spread uniformly
  double remainder_cells = 0;  // the free cells × nθ it is spread over
};

// A sparse belief read back from disk with its metadata.
struct LoadedSparseBelief {
  SparseBeliefData belief;
  BeliefMetadata metadata;
};

// Returns whether the sidecar of `npy_path` names the sparse format (false for
// a dense belief or a sidecar without a format).
Result<bool> IsSparseBeliefFile(const std::string& npy_path);

// Writes `belief` to `npy_path` and its sidecar, each atomically. Errors name the
// file that could not be written.
Status SaveSparseBelief(const std::string& npy_path, const SparseBeliefData& belief,
                        const BeliefMetadata& metadata);

// Returns the sparse belief in `npy_path` and its sidecar. Errors name the file
// and the field: a tile outside the grid, off the tile lattice or repeated
// ("tiles"), an array shape other than the sidecar's ("shape"), a negative or
// non-finite value ("data", "remainder").
Result<LoadedSparseBelief> LoadSparseBelief(const std::string& npy_path);

}  // namespace amloc

#endif  // AMLOC_ENGINE_IO_SPARSE_BELIEF_IO_H_
