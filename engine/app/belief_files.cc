#include "engine/app/belief_files.h"

#include <cmath>
#include <filesystem>
#include <optional>

#include "engine/adaptive/sparse_belief.h"
#include "engine/app/belief_model.h"
#include "engine/world/memory_budget.h"

namespace amloc {

Status SaveRunBelief(const std::string& path, LocalizeFilter& run, BeliefMetadata metadata) {
  if (IsNpzPath(path)) {
    // The archive holds the dense array: an adaptive run's assembled where it fits.
    metadata.extra["model"] = RecordModel(*run.world.model);
    Result<const Belief*> belief = run.filter->DenseBelief();
    if (!belief.ok()) return belief.error();
    return SaveBeliefNpz(path, *belief.value(), metadata);
  }
  if (run.adaptive) {
    if (std::optional<SparseBeliefData> state = run.adaptive->SparseState()) {
      metadata.extra["model"] = RecordModel(*run.world.model);
      return SaveSparseBelief(path, *state, metadata);
    }
    MarkovFilter& coarse = run.adaptive->coarse();
    if (coarse.grid_map().geometry.cells() != run.world.grid_map->geometry.cells())
      metadata.extra["level"] = "coarse";
    metadata.extra["model"] = RecordModel(coarse.model());
    return SaveBelief(path, coarse.belief(), metadata);
  }
  metadata.extra["model"] = RecordModel(*run.world.model);
  Result<const Belief*> belief = run.filter->DenseBelief();
  if (!belief.ok()) return belief.error();
  return SaveBelief(path, *belief.value(), metadata);
}

bool IsNpzPath(const std::string& path) {
  return std::filesystem::path(path).extension() == ".npz";
}

Result<Belief> DenseFromSparse(const SparseBeliefData& sparse, const GridMap& grid_map,
                               std::uint64_t max_bytes, const std::string& file) {
  const GridGeometry& g = grid_map.geometry;
  const GridGeometry& s = sparse.geometry;
  if (s.nx() != g.nx() || s.ny() != g.ny() || s.ntheta() != g.ntheta() ||
      std::fabs(s.xy_res() - g.xy_res()) > 1e-9) {
    return MakeError(file, 0, "shape",
                     "belief grid " + std::to_string(s.nx()) + " x " + std::to_string(s.ny()) +
                         " x " + std::to_string(s.ntheta()) + " does not match the map's grid " +
                         std::to_string(g.nx()) + " x " + std::to_string(g.ny()) + " x " +
                         std::to_string(g.ntheta()));
  }
  const auto bytes = static_cast<std::uint64_t>(static_cast<double>(g.padded_size()) * 4);
  if (g.cells() > kMaxDenseCells || bytes > max_bytes) {
    return MakeError(file, 0, "shape",
                     "the sparse belief's grid would need " + Gib(bytes) +
                         " as a dense array, over the " + Gib(max_bytes) + " allowed");
  }
  return AssembleDense(sparse, grid_map);
}

Result<LoadedBelief> LoadDenseBelief(const std::string& path, const GridMap& grid_map,
                                     std::uint64_t max_bytes) {
  Result<bool> sparse = IsSparseBeliefFile(path);
  if (!sparse.ok()) return sparse.error();
  if (!sparse.value()) return LoadBelief(path);
  Result<LoadedSparseBelief> loaded = LoadSparseBelief(path);
  if (!loaded.ok()) return loaded.error();
  Result<Belief> dense = DenseFromSparse(loaded.value().belief, grid_map, max_bytes, path);
  if (!dense.ok()) return dense.error();
  return LoadedBelief{std::move(dense).value(), std::move(loaded.value().metadata)};
}

}  // namespace amloc
