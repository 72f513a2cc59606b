#include "engine/adaptive/adaptive_filter.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numeric>

#include "engine/world/memory_budget.h"
#include "kernels/belief_kernels.h"
#include "kernels/histogram_kernels.h"

namespace amloc {
namespace {

constexpr double kTileCellsXY = kTileSize * kTileSize;

}  // namespace

AdaptiveFilter::AdaptiveFilter(std::shared_ptr<const GridMap> fine,
                               std::shared_ptr<const SensorModel> model,
                               std::unique_ptr<MarkovFilter> coarse,
                               std::shared_ptr<TileModelCache> cache, const OdometryNoise& noise,
                               const AdaptiveParams& params)
    : fine_(std::move(fine)),
      model_(std::move(model)),
      coarse_(std::move(coarse)),
      cache_(std::move(cache)),
      cover_(*fine_, coarse_->grid_map()),
      sparse_(cache_),
      noise_(noise),
      params_(params) {
  // The aggregate's view of each sensor: how often each expected bin occurs over
  // every free cell and heading of the coarse level (all headings, so the sensor's
  // slice offset does not matter).
  const RangeTableSet& tables = *coarse_->model().tables;
  const GridMap& coarse_map = coarse_->grid_map();
  const GridGeometry& g = coarse_map.geometry;
  const int bins = model_->likelihood.num_bins();
  std::vector<std::vector<double>> per_table(tables.tables.size(), std::vector<double>(bins, 0));
  for (std::size_t t = 0; t < tables.tables.size(); ++t) {
    for (int it = 0; it < g.ntheta(); ++it) {
      for (int iy = 0; iy < g.ny(); ++iy) {
        for (int ix = 0; ix < g.nx(); ++ix) {
          if (coarse_map.IsFree(ix, iy))
            per_table[t][tables.tables[t].BinAt(g.Index(it, iy, ix))]++;
        }
      }
    }
    const double total = std::accumulate(per_table[t].begin(), per_table[t].end(), 0.0);
    for (double& share : per_table[t]) share = total > 0 ? share / total : 0.0;
  }
  for (int table : tables.beam_table) bin_share_.push_back(per_table[table]);
}

std::string AdaptiveFilter::Describe() const {
  const GridGeometry& g = coarse_->grid_map().geometry;
  char level[96];
  std::snprintf(level, sizeof(level), "coarse level %.3g m x %d angles", g.xy_res(), g.ntheta());
  return std::string(level) + " on " + coarse_->Describe() + " + " + std::to_string(kTileSize) +
         "x" + std::to_string(kTileSize) + "-cell tiles on the cpu";
}

double AdaptiveFilter::Predict(const OdometryIncrement& increment) {
  if (!tiled_) {
    const int before = coarse_->resets();
    const double kept = coarse_->Predict(increment);
    resets_ += coarse_->resets() - before;
    return kept;
  }
  const double kept = sparse_.ApplyMotion(PlanMotion(increment, noise_, fine_->geometry)).mass_kept;
  peak_tiles_ = std::max(peak_tiles_, sparse_.tiles().size());
  if (kept <= 0) RestartUniform();
  return kept;
}

double AdaptiveFilter::AggregateLogLikelihood(const std::vector<int>& sensors,
                                              const std::vector<double>& ranges) const {
  const RangeBinning& binning = model_->rig.binning;
  double total = 0;
  for (std::size_t i = 0; i < sensors.size(); ++i) {
    if (ClassifyReading(ranges[i], binning) != ReadingClass::kValid) continue;
    const int s = binning.BinOf(ranges[i]);
    const std::vector<double>& share = bin_share_[sensors[i]];
    double p = 0;
    for (std::size_t d = 0; d < share.size(); ++d)
      p += share[d] * model_->likelihood.Probability(s, static_cast<int>(d));
    total += std::log(std::max(p, 1e-300));
  }
  return total;
}

ReadingCounts AdaptiveFilter::Correct(const std::vector<double>& ranges) {
  std::vector<int> sensors(ranges.size());
  std::iota(sensors.begin(), sensors.end(), 0);
  return CorrectBeams(sensors, ranges);
}

ReadingCounts AdaptiveFilter::CorrectBeam(int k, double range) {
  return CorrectBeams({k}, {range});
}

ReadingCounts AdaptiveFilter::CorrectBeams(const std::vector<int>& sensors,
                                           const std::vector<double>& ranges) {
  if (!tiled_) {
    const int before = coarse_->resets();
    const ReadingCounts counts = sensors.size() == 1 ? coarse_->CorrectBeam(sensors[0], ranges[0])
                                                     : coarse_->Correct(ranges);
    resets_ += coarse_->resets() - before;
    TryHandoff();
    return counts;
  }
  ReadingCounts counts;
  const std::vector<BeamLikelihood> beams = ReadingLikelihoods(*model_, sensors, ranges, counts);
  if (beams.empty()) return counts;
  // Without recovery mixing the aggregate only holds what was truncated, which the
  // dense grid would have kept below its best cells; with it, it stands for every
  // place the robot may have been carried to.
  const double kept =
      sparse_.ApplyBeams(beams, AggregateLogLikelihood(sensors, ranges), last_epsilon_ > 0)
          .mass_kept;
  if (kept <= 0) {
    RestartUniform();
    return counts;
  }
  sparse_.ReleaseBelow(params_.release_mass);
  // Only a run that expects kidnappings (--recovery) gives up its tiles for the
  // aggregate; otherwise, like the dense grid, it keeps what it tracks.
  const bool lost = last_epsilon_ > 0 && sparse_.remainder() >= params_.respread_share;
  if (lost || sparse_.tiles().empty()) Respread();
  return counts;
}

std::vector<double> AdaptiveFilter::RangeHistogram(int k) {
  if (!tiled_) return coarse_->RangeHistogram(k);
  const RangeTableSet& plan = *model_->tables;
  const int table = plan.beam_table[k], offset = plan.beam_offset[k];
  const int n = fine_->geometry.ntheta();
  const auto& tiles = sparse_.tiles();
  std::vector<std::vector<double>> per_tile(tiles.size());
  tbb::parallel_for(std::size_t{0}, tiles.size(), [&](std::size_t i) {
    const Tile& tile = *tiles[i];
    const RangeTable& bins = tile.model->tables.tables[table];
    const GridGeometry& g = tile.belief.geometry();
    per_tile[i].assign(bin_share_[k].size(), 0.0);
    for (int it = 0; it < n; ++it) {
      if (tile.slice_mass[it] == 0) continue;
      const std::size_t at = g.Index((it + offset) % n, 0, 0);
      const std::size_t cells = static_cast<std::size_t>(kTileSize) * kTileSize;
      if (bins.wide()) {
        kernels::AccumulateHistogram(bins.bins16.data() + at, tile.belief.Row(it, 0), cells,
                                     per_tile[i].data());
      } else {
        kernels::AccumulateHistogram(bins.bins8.data() + at, tile.belief.Row(it, 0), cells,
                                     per_tile[i].data());
      }
    }
  });
  std::vector<double> histogram(bin_share_[k].size(), 0.0);
  for (std::size_t d = 0; d < histogram.size(); ++d) {
    histogram[d] = sparse_.remainder() * bin_share_[k][d];
    for (const std::vector<double>& h : per_tile) histogram[d] += h[d];
  }
  return histogram;
}

double AdaptiveFilter::MixUniform(double epsilon) {
  if (epsilon <= 0) return 1;
  last_epsilon_ = epsilon;
  if (!tiled_) return coarse_->MixUniform(epsilon);
  sparse_.MixUniform(epsilon);
  return 1;
}

double AdaptiveFilter::Entropy() {
  if (tiled_) return sparse_.Entropy();
  // Spread evenly over its fine cells, a coarse cell adds ln(fine cells per coarse cell).
  const GridMap& coarse_map = coarse_->grid_map();
  const double fine_cells = static_cast<double>(fine_->free_cells) * fine_->geometry.ntheta();
  const double coarse_cells =
      static_cast<double>(coarse_map.free_cells) * coarse_map.geometry.ntheta();
  return coarse_->Entropy() + (cover_.identity() ? 0.0 : std::log(fine_cells / coarse_cells));
}

PoseEstimate AdaptiveFilter::Estimate() {
  return tiled_ ? sparse_.Estimate() : coarse_->Estimate();
}

Status AdaptiveFilter::CheckDenseFits() const {
  const GridGeometry& g = fine_->geometry;
  const auto bytes = static_cast<std::uint64_t>(g.padded_size() * sizeof(float));
  if (static_cast<double>(g.cells()) <= kMaxDenseCells && bytes <= params_.max_dense_bytes)
    return Status();
  return MakeError("", 0, "representation",
                   "the fine grid of " + std::to_string(g.nx()) + " x " + std::to_string(g.ny()) +
                       " x " + std::to_string(g.ntheta()) + " cells (" + Gib(bytes) +
                       ") is too large to assemble as a dense belief for pictures or "
                       "{belief_out}");
}

Result<PictureGrid> AdaptiveFilter::MakePictureGrid(int max_side) const {
  const GridGeometry& g = fine_->geometry;
  const int factor = std::max(1, (std::max(g.nx(), g.ny()) + max_side - 1) / max_side);
  Result<GridMap> grid = BuildGridMap(fine_->map, g.xy_res() * factor, 1, kMaxDenseCells);
  if (!grid.ok()) return grid.error();
  PictureGrid picture;
  picture.grid_map = std::make_shared<const GridMap>(std::move(grid).value());
  picture.cover = CoarseMap(*fine_, *picture.grid_map);
  return picture;
}

Belief AdaptiveFilter::PictureMarginal(const PictureGrid& picture_grid) const {
  const CoarseMap& to_picture = picture_grid.cover;
  const GridMap& picture = *picture_grid.grid_map;
  const GridGeometry& pg = picture.geometry;
  Belief out(pg);
  const auto raise = [&out](int px, int py, float v) {
    if (px < 0 || py < 0) return;
    float& cell = out.At(0, py, px);
    cell = std::max(cell, v);
  };
  if (tiled_) {
    const TileLayout& layout = sparse_.layout();
    const float rho = static_cast<float>(
        sparse_.free_cells() > 0 ? sparse_.remainder() / sparse_.free_cells() : 0.0);
    if (rho > 0) {
      // Wherever the block holds a free fine cell (the map's own free test of the
      // coarser picture cell may say otherwise).
      for (int iy = 0; iy < fine_->geometry.ny(); ++iy) {
        for (int ix = 0; ix < fine_->geometry.nx(); ++ix) {
          if (fine_->IsFree(ix, iy)) raise(to_picture.Column(ix), to_picture.Row(iy), rho);
        }
      }
    }
    const int n = fine_->geometry.ntheta();
    for (const auto& tile : sparse_.tiles()) {
      const int x0 = layout.TileX(tile->id) * kTileSize, y0 = layout.TileY(tile->id) * kTileSize;
      for (int it = 0; it < n; ++it) {
        if (tile->slice_mass[it] == 0) continue;
        for (int y = 0; y < kTileSize && y0 + y < fine_->geometry.ny(); ++y) {
          for (int x = 0; x < kTileSize && x0 + x < fine_->geometry.nx(); ++x) {
            const float v = tile->belief.At(it, y, x);
            if (v > 0) raise(to_picture.Column(x0 + x), to_picture.Row(y0 + y), v + rho);
          }
        }
      }
    }
    return out;
  }
  // On the coarse level each coarse cell's mass is spread over its free fine cells.
  const Belief& coarse = coarse_->belief();
  const GridGeometry& cg = coarse.geometry();
  for (int ct = 0; ct < cg.ntheta(); ++ct) {
    for (int cy = 0; cy < cg.ny(); ++cy) {
      const auto [y0, y1] = cover_.FineRows(cy);
      if (y0 > y1) continue;
      const float* row = coarse.Row(ct, cy);
      for (int cx = 0; cx < cg.nx(); ++cx) {
        if (row[cx] <= 0) continue;
        const auto [x0, x1] = cover_.FineColumns(cx);
        const double cells = cover_.FineCells(ct, cy, cx);
        if (x0 > x1 || cells <= 0) continue;
        const float v = static_cast<float>(row[cx] / cells);
        for (int py = to_picture.Row(y0); py >= 0 && py <= to_picture.Row(y1); ++py) {
          for (int px = to_picture.Column(x0); px >= 0 && px <= to_picture.Column(x1); ++px)
            raise(px, py, v);
        }
      }
    }
  }
  return out;
}

std::optional<SparseBeliefData> AdaptiveFilter::SparseState() const {
  if (!tiled_) return std::nullopt;
  return sparse_.Export();
}

Status AdaptiveFilter::LoadSparse(const SparseBeliefData& data, const std::string& file) {
  Status imported = sparse_.Import(data, file);
  if (!imported.ok()) return imported;
  tiled_ = true;
  if (sparse_.tiles().empty()) Respread();
  return Status();
}

AdaptiveCheckpoint AdaptiveFilter::SaveCheckpoint() const {
  AdaptiveCheckpoint c;
  c.tiled = tiled_;
  if (tiled_) {
    c.sparse = sparse_.Export();
    c.slice_masses = sparse_.SliceMasses();
  } else {
    c.coarse = coarse_->belief();
  }
  c.handoffs = handoffs_;
  c.respreads = respreads_;
  c.peak_tiles = peak_tiles_;
  c.last_epsilon = last_epsilon_;
  return c;
}

Status AdaptiveFilter::RestoreCheckpoint(const AdaptiveCheckpoint& c, const std::string& file) {
  if (c.tiled) {
    Status restored = sparse_.Restore(c.sparse, c.slice_masses, file);
    if (!restored.ok()) return restored;
  } else {
    const GridGeometry& want = coarse_->grid_map().geometry;
    const GridGeometry& got = c.coarse.geometry();
    if (got.nx() != want.nx() || got.ny() != want.ny() || got.ntheta() != want.ntheta())
      return MakeError(file, 0, "shape",
                       "the checkpoint's coarse belief is not this coarse grid's");
    coarse_->SetBelief(c.coarse);
    sparse_.Reset();
  }
  tiled_ = c.tiled;
  handoffs_ = c.handoffs;
  respreads_ = c.respreads;
  peak_tiles_ = c.peak_tiles;
  last_epsilon_ = c.last_epsilon;
  return Status();
}

float AdaptiveFilter::FineValue(const Belief& coarse, int it, int iy, int ix) const {
  if (!fine_->IsFree(ix, iy)) return 0;  // also outside the grid
  const int cx = cover_.Column(ix), cy = cover_.Row(iy);
  if (cx < 0 || cy < 0) return 0;
  const int ct = cover_.Bin(it);
  const double cells = cover_.FineCells(ct, cy, cx);
  return cells > 0 ? static_cast<float>(coarse.At(ct, cy, cx) / cells) : 0.0f;
}

Result<const Belief*> AdaptiveFilter::DenseBelief() {
  if (!tiled_ && cover_.identity()) return &coarse_->belief();
  Status fits = CheckDenseFits();
  if (!fits.ok()) return fits.error();
  if (tiled_) {
    dense_ = sparse_.ToDense();
    return &dense_;
  }
  const Belief& coarse = coarse_->belief();
  const GridGeometry& g = fine_->geometry;
  dense_ = Belief(g);
  for (int it = 0; it < g.ntheta(); ++it) {
    for (int iy = 0; iy < g.ny(); ++iy) {
      float* row = dense_.Row(it, iy);
      for (int ix = 0; ix < g.nx(); ++ix) row[ix] = FineValue(coarse, it, iy, ix);
    }
  }
  return &dense_;
}

void AdaptiveFilter::RestartUniform() {
  ++resets_;
  sparse_.Reset();
  coarse_->ResetUniform();
  tiled_ = false;
}

void AdaptiveFilter::TryHandoff() {
  const TileLayout& layout = sparse_.layout();
  const int n = fine_->geometry.ntheta();
  const double tile_cells = kTileCellsXY * n;
  // The entropy bounds how many cells the mass covers: exp(H) ≥ cells holding it.
  const double max_cells = static_cast<double>(params_.max_tiles) * tile_cells;
  if (Entropy() > std::log(max_cells)) return;
  const Belief& coarse = coarse_->belief();
  const GridGeometry& cg = coarse.geometry();
  // Mass per (x, y) coarse cell, then per fine tile by the share of overlap.
  std::vector<double> mass_xy(static_cast<std::size_t>(cg.nx()) * cg.ny(), 0.0);
  for (int ct = 0; ct < cg.ntheta(); ++ct) {
    for (int cy = 0; cy < cg.ny(); ++cy) {
      const float* row = coarse.Row(ct, cy);
      for (int cx = 0; cx < cg.nx(); ++cx) {
        if (row[cx] > 0) mass_xy[static_cast<std::size_t>(cy) * cg.nx() + cx] += row[cx];
      }
    }
  }
  std::vector<double> tile_mass(static_cast<std::size_t>(layout.tiles_x) * layout.tiles_y, 0.0);
  for (int cy = 0; cy < cg.ny(); ++cy) {
    const auto [y0, y1] = cover_.FineRows(cy);
    if (y0 > y1) continue;
    for (int cx = 0; cx < cg.nx(); ++cx) {
      const double m = mass_xy[static_cast<std::size_t>(cy) * cg.nx() + cx];
      const auto [x0, x1] = cover_.FineColumns(cx);
      if (m == 0 || x0 > x1) continue;
      const double per_cell = m / ((x1 - x0 + 1) * static_cast<double>(y1 - y0 + 1));
      for (int ty = y0 / kTileSize; ty <= y1 / kTileSize; ++ty) {
        const int rows =
            std::min(y1, ty * kTileSize + kTileSize - 1) - std::max(y0, ty * kTileSize) + 1;
        for (int tx = x0 / kTileSize; tx <= x1 / kTileSize; ++tx) {
          const int cols =
              std::min(x1, tx * kTileSize + kTileSize - 1) - std::max(x0, tx * kTileSize) + 1;
          tile_mass[layout.Id(tx, ty)] += per_cell * rows * cols;
        }
      }
    }
  }
  std::vector<std::int64_t> order;
  for (std::size_t id = 0; id < tile_mass.size(); ++id) {
    if (tile_mass[id] > 0) order.push_back(static_cast<std::int64_t>(id));
  }
  std::sort(order.begin(), order.end(), [&](std::int64_t a, std::int64_t b) {
    return tile_mass[a] != tile_mass[b] ? tile_mass[a] > tile_mass[b] : a < b;
  });
  const double target = 1 - params_.handoff_leftover - 2 * last_epsilon_;
  double held = 0;
  std::vector<std::int64_t> chosen;
  for (std::int64_t id : order) {
    if (held >= target) break;
    if (static_cast<std::int64_t>(chosen.size()) >= params_.max_tiles) return;
    chosen.push_back(id);
    held += tile_mass[id];
  }
  // The tiles must also be cheaper than the coarse grid they replace.
  if (chosen.empty() || chosen.size() * tile_cells * 2 > static_cast<double>(cg.cells())) return;
  std::sort(chosen.begin(), chosen.end());
  sparse_.Reset();
  sparse_.Load(chosen, [&](std::int64_t id, Belief& belief) {
    const int x0 = layout.TileX(id) * kTileSize, y0 = layout.TileY(id) * kTileSize;
    for (int it = 0; it < n; ++it) {
      for (int y = 0; y < kTileSize; ++y) {
        for (int x = 0; x < kTileSize; ++x)
          belief.At(it, y, x) = FineValue(coarse, it, y0 + y, x0 + x);
      }
    }
  });
  sparse_.set_remainder(std::max(0.0, 1 - sparse_.sparse_mass()));
  peak_tiles_ = std::max(peak_tiles_, sparse_.tiles().size());
  tiled_ = true;
  ++handoffs_;
}

void AdaptiveFilter::Respread() {
  const GridMap& coarse_map = coarse_->grid_map();
  const GridGeometry& cg = coarse_map.geometry;
  const TileLayout& layout = sparse_.layout();
  const int n = fine_->geometry.ntheta();
  Belief belief(cg);
  for (const auto& tile : sparse_.tiles()) {
    const int x0 = layout.TileX(tile->id) * kTileSize, y0 = layout.TileY(tile->id) * kTileSize;
    for (int it = 0; it < n; ++it) {
      if (tile->slice_mass[it] == 0) continue;
      const int ct = cover_.Bin(it);
      for (int y = 0; y < kTileSize && y0 + y < fine_->geometry.ny(); ++y) {
        const int cy = cover_.Row(y0 + y);
        for (int x = 0; x < kTileSize && x0 + x < fine_->geometry.nx(); ++x) {
          const int cx = cover_.Column(x0 + x);
          const float v = tile->belief.At(it, y, x);
          if (v > 0 && cx >= 0 && cy >= 0 && coarse_map.IsFree(cx, cy)) belief.At(ct, cy, cx) += v;
        }
      }
    }
  }
  const float share = static_cast<float>(
      sparse_.remainder() / (static_cast<double>(coarse_map.free_cells) * cg.ntheta()));
  for (int ct = 0; ct < cg.ntheta(); ++ct) {
    for (int cy = 0; cy < cg.ny(); ++cy) {
      float* row = belief.Row(ct, cy);
      for (int cx = 0; cx < cg.nx(); ++cx) {
        if (coarse_map.IsFree(cx, cy)) row[cx] += share;
      }
    }
  }
  kernels::Scale(belief.data(), cg.padded_size(), static_cast<float>(1.0 / TotalMass(belief)));
  coarse_->SetBelief(belief);
  sparse_.Reset();
  tiled_ = false;
  ++respreads_;
}

}  // namespace amloc
