// A run's belief to and from files, whichever representation holds it: dense
// files (engine/io/belief_io.h) for the dense grid, sparse files
// (engine/io/sparse_belief_io.h) for the adaptive belief's tiles.
#ifndef AMLOC_ENGINE_APP_BELIEF_FILES_H_
#define AMLOC_ENGINE_APP_BELIEF_FILES_H_

#include <cstdint>
#include <string>

#include "engine/app/localize_filter.h"
#include "engine/io/belief_io.h"
#include "engine/io/sparse_belief_io.h"

namespace amloc {

// Writes the belief of `run` to `path`: the dense grid as a dense file; the
// adaptive belief's tiles as a sparse file or, while it is still on a coarse
// level coarser than the grid, that level as a dense file of the coarse grid
// (extra.level "coarse"). A `.npz` path gets a compressed archive of the dense
// array on the grid (SaveBeliefNpz; an adaptive belief assembled, refused where
// that does not fit). The sidecar's extra.model records the model that computed
// it (belief_model.h).
Status SaveRunBelief(const std::string& path, LocalizeFilter& run, BeliefMetadata metadata);

// Returns whether `path` names a compressed archive (.npz) rather than a .npy file.
bool IsNpzPath(const std::string& path);

// Returns `sparse` as a dense array on the grid of `grid_map`, its remainder spread
// evenly over the map's free cells. Errors (naming `file`): another grid
// ("shape"), an array over `max_bytes` ("shape", with both sizes).
Result<Belief> DenseFromSparse(const SparseBeliefData& sparse, const GridMap& grid_map,
                               std::uint64_t max_bytes, const std::string& file);

// Returns the belief in `path`, dense or sparse, as a dense array on `grid_map`'s
// grid (as DenseFromSparse for a sparse file); errors as LoadBelief and
// DenseFromSparse.
Result<LoadedBelief> LoadDenseBelief(const std::string& path, const GridMap& grid_map,
                                     std::uint64_t max_bytes);

}  // namespace amloc

#endif  // AMLOC_ENGINE_APP_BELIEF_FILES_H_
