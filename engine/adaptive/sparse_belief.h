// The adaptive belief on the fine grid: Bel = S + r·U, a sparse part S held in
// tiles (tile_model.h) where the mass is, and a share r spread uniformly (U) over
// every free cell of the grid, the aggregate of the negligible remainder. A tile
// whose mass falls below a threshold returns it to r; a tile next to mass is
// added (empty) before a motion update can move mass into it. Every update
// touches the active tiles only, so its cost follows the support of the mass.
//
// Each operation runs the CPU kernels (kernels/belief_kernels.h) on the tiles, in
// parallel over tiles with oneTBB; sums are reduced in tile order, so results do
// not depend on the thread count.
#ifndef AMLOC_ENGINE_ADAPTIVE_SPARSE_BELIEF_H_
#define AMLOC_ENGINE_ADAPTIVE_SPARSE_BELIEF_H_

#include <cstdint>
#include <memory>
#include <unordered_map>
#include <vector>

#include "engine/adaptive/tile_model.h"
#include "engine/backend/filter_backend.h"
#include "engine/backend/motion_plan.h"
#include "engine/filter/pose_estimate.h"
#include "engine/grid/belief.h"
#include "engine/io/sparse_belief_io.h"

namespace amloc {

// One active tile: its model and its part of S, with the mass of each slice.
struct Tile {
  std::int64_t id = 0;
  std::shared_ptr<const TileModel> model;
  Belief belief;                   // over model->grid_map.geometry
  Belief scratch;                  // the motion update's output; the sensor update's sums
  std::vector<double> slice_mass;  // Σ belief per θ slice; 0 exactly when the slice is empty
  double mass = 0;
};

class SparseBelief {
 public:
  // An empty S with all mass in the remainder (r = 1) over the tiles of `cache`.
  explicit SparseBelief(std::shared_ptr<TileModelCache> cache);

  // Empties S and puts all mass in the remainder.
  void Reset();
  // Activates the tiles `ids` (distinct, each with a free cell) with `values`:
  // for tile i, values(tile, belief) fills its belief; the caller then sets the
  // remainder. Tiles already active are overwritten.
  template <typename Fill>
  void Load(const std::vector<std::int64_t>& ids, const Fill& fill);
  // Replaces the belief by `dense` (on the fine grid): every tile holding mass, r = 0.
  void LoadDense(const Belief& dense);
  // Sets the remainder share r.
  void set_remainder(double r) { remainder_ = r; }
  // Returns S and r as a sparse belief file holds them (sparse_belief_io.h).
  SparseBeliefData Export() const;
  // Replaces the belief by `data`, normalised. Errors (naming `file`): another
  // grid or tile size ("shape"), a tile without a free cell ("tiles"), no mass ("data").
  Status Import(const SparseBeliefData& data, const std::string& file);
  // Returns every tile's slice masses, tile by tile in Export's order.
  std::vector<double> SliceMasses() const;
  // Puts back exactly what Export and SliceMasses returned (a checkpoint): the same
  // tiles, values, masses and remainder, nothing renormalised. Errors as Import's.
  Status Restore(const SparseBeliefData& data, const std::vector<double>& slice_masses,
                 const std::string& file);

  // Adds the empty tiles within reach of `plan` around every tile with mass, then
  // shifts, blurs and rotates S (U is invariant), drops mass on non-free cells
  // and renormalises. Returns the mass kept before renormalising.
  UpdateResult ApplyMotion(const MotionPlan& plan);
  // Multiplies S by the beams' likelihoods cell by cell and r by
  // exp(remainder_log_likelihood), the aggregate's likelihood of the same
  // readings, then renormalises. Unless `aggregate_may_lead`, the aggregate's
  // likelihood is capped at S's mean, so its share never grows on what is
  // tracked. Returns the mass kept (likelihoods scaled by exp(−max)).
  UpdateResult ApplyBeams(const std::vector<BeamLikelihood>& beams, double remainder_log_likelihood,
                          bool aggregate_may_lead = true);
  // Bel ← (1 − ε)·Bel + ε·U.
  void MixUniform(double epsilon);
  // Returns every tile with less than `mass` to the remainder; returns how many.
  int ReleaseBelow(double mass);

  // Returns H(S + r·U) over the fine grid, exactly (accumulated in double).
  double Entropy() const;
  // Returns the estimate around the most likely cell of S (r·U adds the same to
  // every free cell and is left out of the mode's moments); requires S ≠ 0.
  PoseEstimate Estimate() const;
  // Returns S + r·U on the fine grid (which must fit in memory).
  Belief ToDense() const;

  double remainder() const { return remainder_; }
  // Σ S (the sparse part's mass).
  double sparse_mass() const;
  const std::vector<std::unique_ptr<Tile>>& tiles() const { return tiles_; }
  const TileLayout& layout() const { return cache_->layout(); }
  // Free cells of the fine grid, every heading: the support of U.
  double free_cells() const { return free_cells_; }
  // Returns the active tile `id`, or null.
  const Tile* Find(std::int64_t id) const;

 private:
  // Returns the ids of the tiles of `data`, checked to fit this grid (errors name `file`).
  Result<std::vector<std::int64_t>> TileIdsOf(const SparseBeliefData& data,
                                              const std::string& file) const;
  // Adds empty tiles for `ids` not yet active (those without a free cell are skipped).
  void Activate(const std::vector<std::int64_t>& ids);
  // Sets the slice masses and the mass of `tile` from its belief.
  static void Recount(Tile& tile);
  // Multiplies every non-empty slice of S by `factor`, keeping the slice masses.
  void ScaleTiles(float factor);
  // Scales S by 1/total and r likewise; total > 0.
  void Renormalize(double total);
  // Keeps tiles_ sorted by id (the reduction order) and index_ in step.
  void Reindex();

  std::shared_ptr<TileModelCache> cache_;
  std::vector<std::unique_ptr<Tile>> tiles_;  // sorted by id
  std::unordered_map<std::int64_t, Tile*> index_;
  double remainder_ = 1;
  double free_cells_ = 0;
};

// Returns `data` as a dense array on the grid of `grid_map` (the grid it was
// saved from): each tile's values on the free cells it covers, plus
// remainder / remainder_cells on every free cell.
Belief AssembleDense(const SparseBeliefData& data, const GridMap& grid_map);

template <typename Fill>
void SparseBelief::Load(const std::vector<std::int64_t>& ids, const Fill& fill) {
  Activate(ids);
  for (std::int64_t id : ids) {
    const auto found = index_.find(id);
    if (found == index_.end()) continue;
    Tile& tile = *found->second;
    fill(tile.id, tile.belief);
    Recount(tile);
  }
}

}  // namespace amloc

#endif  // AMLOC_ENGINE_ADAPTIVE_SPARSE_BELIEF_H_
