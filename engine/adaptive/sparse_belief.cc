#include "engine/adaptive/sparse_belief.h"

#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>

#include "engine/common/aligned_buffer.h"
#include "kernels/belief_kernels.h"

namespace amloc {
namespace {

constexpr int kSliceCells = kTileSize * kTileSize;

int FloorDiv(int a, int b) { return a >= 0 ? a / b : -((-a + b - 1) / b); }
int Wrap(int i, int n) { return ((i % n) + n) % n; }

// Runs body(i) for every tile index in parallel.
template <typename Body>
void ForEachTile(std::size_t count, const Body& body) {
  tbb::parallel_for(std::size_t{0}, count, [&](std::size_t i) { body(i); });
}

// The tiles around one output tile, (2·radius + 1)² of them, row by row; null where none.
struct Neighbourhood {
  int radius = 0;
  std::vector<const Tile*> tiles;

  const Tile* At(int dx, int dy) const {
    return tiles[static_cast<std::size_t>((dy + radius) * (2 * radius + 1) + dx + radius)];
  }
  // Returns whether slice `it` is empty in every tile of the neighbourhood.
  bool SliceEmpty(int it) const {
    return std::all_of(tiles.begin(), tiles.end(),
                       [it](const Tile* t) { return t == nullptr || t->slice_mass[it] == 0; });
  }
};

// Copies slice `it` of the cells [x0, x0 + width) × [y0, y0 + height) (relative to
// the centre tile's first cell) out of the neighbourhood into `window`, zeros
// where no tile is.
void GatherWindow(const Neighbourhood& around, int it, int x0, int y0, int width, int height,
                  float* window) {
  for (int wy = 0; wy < height; ++wy) {
    const int ly = y0 + wy;
    const int ty = FloorDiv(ly, kTileSize);
    const int row = ly - ty * kTileSize;
    float* out = window + static_cast<std::size_t>(wy) * width;
    for (int lx = x0; lx < x0 + width;) {
      const int tx = FloorDiv(lx, kTileSize);
      const int end = std::min(x0 + width, (tx + 1) * kTileSize);
      const Tile* tile = (std::abs(tx) <= around.radius && std::abs(ty) <= around.radius)
                             ? around.At(tx, ty)
                             : nullptr;
      float* dst = out + (lx - x0);
      if (tile == nullptr || tile->slice_mass[it] == 0) {
        std::memset(dst, 0, static_cast<std::size_t>(end - lx) * sizeof(float));
      } else {
        std::memcpy(dst, tile->belief.Row(it, row) + (lx - tx * kTileSize),
                    static_cast<std::size_t>(end - lx) * sizeof(float));
      }
      lx = end;
    }
  }
}

// Per worker thread: the motion update's window, passes and shifted slices.
struct MotionScratch {
  std::vector<float> window, between, shifted_rows;
  AlignedBuffer<float> shifted;  // ntheta slices of one tile
  std::vector<char> shifted_used;
};

}  // namespace

SparseBelief::SparseBelief(std::shared_ptr<TileModelCache> cache)
    : cache_(std::move(cache)),
      free_cells_(static_cast<double>(cache_->grid_map().free_cells) *
                  cache_->layout().fine.ntheta()) {}

void SparseBelief::Reset() {
  tiles_.clear();
  index_.clear();
  remainder_ = 1;
}

const Tile* SparseBelief::Find(std::int64_t id) const {
  const auto found = index_.find(id);
  return found == index_.end() ? nullptr : found->second;
}

double SparseBelief::sparse_mass() const {
  double total = 0;
  for (const auto& tile : tiles_) total += tile->mass;
  return total;
}

void SparseBelief::Reindex() {
  std::sort(
      tiles_.begin(), tiles_.end(),
      [](const std::unique_ptr<Tile>& a, const std::unique_ptr<Tile>& b) { return a->id < b->id; });
  index_.clear();
  for (const auto& tile : tiles_) index_[tile->id] = tile.get();
}

void SparseBelief::Activate(const std::vector<std::int64_t>& ids) {
  std::vector<std::int64_t> added;
  const TileLayout& layout = cache_->layout();
  for (std::int64_t id : ids) {
    if (index_.count(id) == 0 && cache_->FreeCells(layout.TileX(id), layout.TileY(id)) > 0)
      added.push_back(id);
  }
  if (added.empty()) return;
  const std::vector<std::shared_ptr<const TileModel>> models = cache_->Get(added);
  const int n = layout.fine.ntheta();
  for (std::size_t i = 0; i < added.size(); ++i) {
    auto tile = std::make_unique<Tile>();
    tile->id = added[i];
    tile->model = models[i];
    tile->belief = Belief(models[i]->grid_map.geometry);
    tile->scratch = Belief(models[i]->grid_map.geometry);
    tile->slice_mass.assign(n, 0.0);
    index_[tile->id] = tile.get();
    tiles_.push_back(std::move(tile));
  }
  Reindex();
}

void SparseBelief::Recount(Tile& tile) {
  tile.mass = 0;
  for (std::size_t it = 0; it < tile.slice_mass.size(); ++it) {
    tile.slice_mass[it] = kernels::Sum(tile.belief.Row(static_cast<int>(it), 0), kSliceCells);
    tile.mass += tile.slice_mass[it];
  }
}

void SparseBelief::ScaleTiles(float factor) {
  const int n = cache_->layout().fine.ntheta();
  ForEachTile(tiles_.size(), [&](std::size_t i) {
    Tile& tile = *tiles_[i];
    tile.mass = 0;
    for (int it = 0; it < n; ++it) {
      if (tile.slice_mass[it] == 0) continue;
      kernels::Scale(tile.belief.Row(it, 0), kSliceCells, factor);
      tile.slice_mass[it] *= factor;
      tile.mass += tile.slice_mass[it];
    }
  });
}

void SparseBelief::Renormalize(double total) {
  ScaleTiles(static_cast<float>(1.0 / total));
  remainder_ /= total;
}

UpdateResult SparseBelief::ApplyMotion(const MotionPlan& plan) {
  if (plan.identity) return UpdateResult{1.0};
  const TileLayout& layout = cache_->layout();
  const int n = layout.fine.ntheta();
  // How far (cells) the plan can move mass in x or y, and so how many tiles around
  // each tile with mass can receive some.
  int reach = 0;
  for (int it = 0; it < n; ++it) {
    for (const ShiftKernel* k : {&plan.x_kernels[it], &plan.y_kernels[it]}) {
      const int last = k->first + static_cast<int>(k->weights.size()) - 1;
      reach = std::max({reach, std::abs(k->first), std::abs(last)});
    }
  }
  const int radius = (reach + kTileSize - 1) / kTileSize;
  std::vector<std::int64_t> wanted;
  for (const auto& tile : tiles_) {
    if (tile->mass == 0) continue;
    const int tx = layout.TileX(tile->id), ty = layout.TileY(tile->id);
    for (int dy = -radius; dy <= radius; ++dy) {
      for (int dx = -radius; dx <= radius; ++dx) {
        if (layout.Contains(tx + dx, ty + dy)) wanted.push_back(layout.Id(tx + dx, ty + dy));
      }
    }
  }
  std::sort(wanted.begin(), wanted.end());
  wanted.erase(std::unique(wanted.begin(), wanted.end()), wanted.end());
  Activate(wanted);

  tbb::enumerable_thread_specific<MotionScratch> scratch([n] {
    MotionScratch s;
    s.shifted = AlignedBuffer<float>(static_cast<std::size_t>(n) * kSliceCells);
    s.shifted_used.assign(n, 0);
    return s;
  });
  // Slice masses of the output, kept apart while neighbours still read the input's.
  std::vector<std::vector<double>> output_mass(tiles_.size(), std::vector<double>(n, 0.0));
  ForEachTile(tiles_.size(), [&](std::size_t i) {
    Tile& out = *tiles_[i];
    const int tx = layout.TileX(out.id), ty = layout.TileY(out.id);
    Neighbourhood around{radius, {}};
    for (int dy = -radius; dy <= radius; ++dy) {
      for (int dx = -radius; dx <= radius; ++dx) {
        around.tiles.push_back(layout.Contains(tx + dx, ty + dy) ? Find(layout.Id(tx + dx, ty + dy))
                                                                 : nullptr);
      }
    }
    MotionScratch& s = scratch.local();
    // Per source slice: the separable shift-and-blur, y first, then x (as the dense backend).
    for (int it = 0; it < n; ++it) {
      s.shifted_used[it] = 0;
      if (around.SliceEmpty(it)) continue;
      const ShiftKernel& ky = plan.y_kernels[it];
      const ShiftKernel& kx = plan.x_kernels[it];
      const int taps_y = static_cast<int>(ky.weights.size());
      const int taps_x = static_cast<int>(kx.weights.size());
      const int width = kTileSize + taps_x - 1, height = kTileSize + taps_y - 1;
      s.window.resize(static_cast<std::size_t>(width) * height);
      s.between.assign(static_cast<std::size_t>(width) * kTileSize, 0.0f);
      s.shifted_rows.assign(static_cast<std::size_t>(width) * kTileSize, 0.0f);
      GatherWindow(around, it, -kx.first - (taps_x - 1), -ky.first - (taps_y - 1), width, height,
                   s.window.data());
      for (int j = 0; j < taps_y; ++j) {
        kernels::AddShiftedScaled(
            s.window.data() + static_cast<std::size_t>(taps_y - 1 - j) * width, s.between.data(),
            s.between.size(), 0, ky.weights[j]);
      }
      for (int j = 0; j < taps_x; ++j) {
        kernels::AddShiftedScaled(s.between.data(), s.shifted_rows.data(), s.between.size(),
                                  -(taps_x - 1 - j), kx.weights[j]);
      }
      float* slice = s.shifted.data() + static_cast<std::size_t>(it) * kSliceCells;
      for (int r = 0; r < kTileSize; ++r) {
        std::memcpy(slice + r * kTileSize,
                    s.shifted_rows.data() + static_cast<std::size_t>(r) * width,
                    kTileSize * sizeof(float));
      }
      s.shifted_used[it] = 1;
    }
    // Per output slice: mix the shifted slices over θ, drop mass on non-free cells.
    std::vector<const float*> rows;
    std::vector<float> weights;
    for (int it = 0; it < n; ++it) {
      rows.clear();
      weights.clear();
      for (std::size_t j = 0; j < plan.theta.weights.size(); ++j) {
        const int source = Wrap(it - plan.theta.first - static_cast<int>(j), n);
        if (!s.shifted_used[source]) continue;
        rows.push_back(s.shifted.data() + static_cast<std::size_t>(source) * kSliceCells);
        weights.push_back(plan.theta.weights[j]);
      }
      float* dst = out.scratch.Row(it, 0);
      if (rows.empty()) {  // nothing reaches this slice
        std::memset(dst, 0, kSliceCells * sizeof(float));
        continue;
      }
      kernels::WeightedSum(rows.data(), weights.data(), rows.size(), kSliceCells, dst);
      kernels::ApplyMask(dst, out.model->grid_map.free.data(), kSliceCells);
      output_mass[i][it] = kernels::Sum(dst, kSliceCells);
    }
  });
  double total = 0;
  for (std::size_t i = 0; i < tiles_.size(); ++i) {
    Tile& tile = *tiles_[i];
    std::swap(tile.belief, tile.scratch);
    tile.slice_mass = std::move(output_mass[i]);
    tile.mass = 0;
    for (double m : tile.slice_mass) tile.mass += m;
    total += tile.mass;
  }
  const double kept = total + remainder_;
  if (kept > 0) Renormalize(kept);
  return UpdateResult{kept};
}

UpdateResult SparseBelief::ApplyBeams(const std::vector<BeamLikelihood>& beams,
                                      double remainder_log_likelihood, bool aggregate_may_lead) {
  if (beams.empty()) return UpdateResult{1.0};
  const int n = cache_->layout().fine.ntheta();
  const double mass_before = sparse_mass();
  std::vector<float> tile_max(tiles_.size(), -std::numeric_limits<float>::infinity());
  // Phase A: the scan's log-likelihood per cell, and its maximum where S > 0.
  ForEachTile(tiles_.size(), [&](std::size_t i) {
    Tile& tile = *tiles_[i];
    const GridGeometry& g = tile.belief.geometry();
    for (int it = 0; it < n; ++it) {
      if (tile.slice_mass[it] == 0) continue;
      float* acc = tile.scratch.Row(it, 0);
      std::memset(acc, 0, kSliceCells * sizeof(float));
      for (const BeamLikelihood& beam : beams) {
        const RangeTable& table = tile.model->tables.tables[beam.table];
        const std::size_t at = g.Index((it + beam.offset) % n, 0, 0);
        if (table.wide()) {
          kernels::AddLookup(table.bins16.data() + at, beam.log_likelihood, kSliceCells, acc);
        } else {
          kernels::AddLookup(table.bins8.data() + at, beam.log_likelihood, kSliceCells, acc);
        }
      }
      tile_max[i] = std::max(tile_max[i],
                             kernels::MaxWherePositive(acc, tile.belief.Row(it, 0), kSliceCells));
    }
  });
  float offset = -std::numeric_limits<float>::infinity();
  for (float m : tile_max) offset = std::max(offset, m);
  if (remainder_ > 0) offset = std::max(offset, static_cast<float>(remainder_log_likelihood));
  if (!std::isfinite(offset)) return UpdateResult{0.0};
  // Phase B: S ← S · exp(log-likelihood − max), r likewise.
  ForEachTile(tiles_.size(), [&](std::size_t i) {
    Tile& tile = *tiles_[i];
    tile.mass = 0;
    for (int it = 0; it < n; ++it) {
      if (tile.slice_mass[it] == 0) continue;
      float* bel = tile.belief.Row(it, 0);
      kernels::MultiplyByExp(bel, tile.scratch.Row(it, 0), kSliceCells, offset);
      tile.slice_mass[it] = kernels::Sum(bel, kSliceCells);
      tile.mass += tile.slice_mass[it];
    }
  });
  double factor = std::exp(remainder_log_likelihood - static_cast<double>(offset));
  // Capped, the aggregate gains no share on S: its factor is at most S's mean.
  if (!aggregate_may_lead && mass_before > 0)
    factor = std::min(factor, sparse_mass() / mass_before);
  remainder_ *= factor;
  const double kept = sparse_mass() + remainder_;
  if (kept > 0) Renormalize(kept);
  return UpdateResult{kept};
}

void SparseBelief::MixUniform(double epsilon) {
  if (epsilon <= 0) return;
  ScaleTiles(static_cast<float>(1 - epsilon));
  remainder_ = (1 - epsilon) * remainder_ + epsilon;
}

int SparseBelief::ReleaseBelow(double mass) {
  int released = 0;
  std::vector<std::unique_ptr<Tile>> kept;
  for (auto& tile : tiles_) {
    if (tile->mass < mass) {
      remainder_ += tile->mass;
      ++released;
    } else {
      kept.push_back(std::move(tile));
    }
  }
  tiles_ = std::move(kept);
  if (released > 0) Reindex();
  return released;
}

double SparseBelief::Entropy() const {
  const int n = cache_->layout().fine.ntheta();
  const double rho = free_cells_ > 0 ? remainder_ / free_cells_ : 0.0;
  std::vector<double> terms(tiles_.size(), 0.0);
  ForEachTile(tiles_.size(), [&](std::size_t i) {
    const Tile& tile = *tiles_[i];
    for (int it = 0; it < n; ++it) {
      if (tile.slice_mass[it] == 0) continue;
      const float* p = tile.belief.Row(it, 0);
      if (rho == 0) {
        terms[i] += kernels::EntropySum(p, kSliceCells);
        continue;
      }
      // The cell holds s + ρ; its −ρ ln ρ is counted with every free cell below.
      for (int c = 0; c < kSliceCells; ++c) {
        if (p[c] <= 0) continue;
        const double q = p[c] + rho;
        terms[i] += -q * std::log(q) + rho * std::log(rho);
      }
    }
  });
  double entropy = rho > 0 ? -free_cells_ * rho * std::log(rho) : 0.0;
  for (double t : terms) entropy += t;
  return entropy;
}

PoseEstimate SparseBelief::Estimate() const {
  const TileLayout& layout = cache_->layout();
  const int n = layout.fine.ntheta();
  // Per tile its maximum and where (the lowest index of equal maxima).
  struct Peak {
    float value = -1;
    int it = 0, y = 0, x = 0;
  };
  std::vector<Peak> peaks(tiles_.size());
  ForEachTile(tiles_.size(), [&](std::size_t i) {
    const Tile& tile = *tiles_[i];
    for (int it = 0; it < n; ++it) {
      if (tile.slice_mass[it] == 0) continue;
      const float* row = tile.belief.Row(it, 0);
      const float* top = std::max_element(row, row + kSliceCells);
      if (*top > peaks[i].value) {
        const int at = static_cast<int>(top - row);
        peaks[i] = Peak{*top, it, at / kTileSize, at % kTileSize};
      }
    }
  });
  // Equal maxima go to the lowest (θ, y, x) of the fine grid, as the dense ArgMax.
  std::size_t best = 0;
  auto global = [&](std::size_t i) {
    const int tx = layout.TileX(tiles_[i]->id), ty = layout.TileY(tiles_[i]->id);
    return std::make_tuple(peaks[i].it, ty * kTileSize + peaks[i].y, tx * kTileSize + peaks[i].x);
  };
  for (std::size_t i = 1; i < tiles_.size(); ++i) {
    if (peaks[i].value > peaks[best].value ||
        (peaks[i].value == peaks[best].value && global(i) < global(best)))
      best = i;
  }
  // The mode window around the peak, copied out of the tiles around it.
  const ModeWindow window;
  const int radius =
      static_cast<int>(std::ceil(window.radius_xy / layout.fine.xy_res() / kTileSize));
  const int tx = layout.TileX(tiles_[best]->id), ty = layout.TileY(tiles_[best]->id);
  const int side = (2 * radius + 1) * kTileSize;
  const double res = layout.fine.xy_res();
  Belief local(GridGeometry::Create(layout.fine.origin_x() + (tx - radius) * kTileSize * res,
                                    layout.fine.origin_y() + (ty - radius) * kTileSize * res, res,
                                    side, side, n)
                   .value());
  for (int dy = -radius; dy <= radius; ++dy) {
    for (int dx = -radius; dx <= radius; ++dx) {
      if (!layout.Contains(tx + dx, ty + dy)) continue;
      const Tile* tile = Find(layout.Id(tx + dx, ty + dy));
      if (tile == nullptr) continue;
      for (int it = 0; it < n; ++it) {
        if (tile->slice_mass[it] == 0) continue;
        for (int y = 0; y < kTileSize; ++y) {
          std::memcpy(local.Row(it, (dy + radius) * kTileSize + y) + (dx + radius) * kTileSize,
                      tile->belief.Row(it, y), kTileSize * sizeof(float));
        }
      }
    }
  }
  const Peak& peak = peaks[best];
  PoseEstimate estimate = EstimatePoseAt(
      local,
      local.geometry().Index(peak.it, radius * kTileSize + peak.y, radius * kTileSize + peak.x));
  estimate.cell_ix += (tx - radius) * kTileSize;
  estimate.cell_iy += (ty - radius) * kTileSize;
  return estimate;
}

}  // namespace amloc
