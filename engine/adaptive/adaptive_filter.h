// The adaptive representation of the belief (docs/adaptive.md): global
// localization runs on a coarse dense grid while the belief is spread; once the
// mass fits few enough tiles it moves to the fine grid's tiles (sparse_belief.h),
// the rest kept as a uniform aggregate. When the aggregate comes to hold most
// of the mass (the robot was kidnapped, the tiles lost it), the belief goes back
// to the coarse level. Where the fine grid fits the coarse budget the coarse
// level is the fine grid itself, so the first updates are the dense filter's.
#ifndef AMLOC_ENGINE_ADAPTIVE_ADAPTIVE_FILTER_H_
#define AMLOC_ENGINE_ADAPTIVE_ADAPTIVE_FILTER_H_

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "engine/adaptive/coarse_map.h"
#include "engine/adaptive/sparse_belief.h"
#include "engine/filter/belief_filter.h"
#include "engine/filter/markov_filter.h"

namespace amloc {

// When the belief moves between the levels, and what the tiles may hold.
struct AdaptiveParams {
  // The tiles take over when the tiles holding all but this mass (plus twice the
  // recovery share) number at most max_tiles. Small, so that a mode the scans
  // later favour is not left behind in the aggregate.
  double handoff_leftover = 1e-12;
  std::int64_t max_tiles = 4096;
  // A tile whose mass falls below this returns it to the uniform aggregate: the
  // smallest normal float, as low as the dense grid keeps a cell, since one scan
  // can raise a pose by 10^25 and more.
  double release_mass = 1e-38;
  // Under recovery mixing, the belief goes back to the coarse level when the
  // aggregate holds this share.
  double respread_share = 0.5;
  // The largest fine grid DenseBelief assembles (pictures, --belief-out).
  std::uint64_t max_dense_bytes = 1ull << 30;
};

// A grid of the same map with one angle bin for belief pictures, and how it
// covers the fine grid.
struct PictureGrid {
  std::shared_ptr<const GridMap> grid_map;
  CoarseMap cover;  // fine → picture cells
};

// What the filter holds between updates, exactly, for a checkpoint: the level
// the belief is on with its values, and the counts the summary reports.
struct AdaptiveCheckpoint {
  bool tiled = false;
  Belief coarse;                     // the coarse level's belief, when not tiled
  SparseBeliefData sparse;           // the tiles (empty ones too) and r, when tiled
  std::vector<double> slice_masses;  // the tiles' slice masses, when tiled
  int handoffs = 0;
  int respreads = 0;
  std::uint64_t peak_tiles = 0;
  double last_epsilon = 0;
};

class AdaptiveFilter : public BeliefFilter {
 public:
  // A filter on the fine grid `fine` (its tables are never cast whole) starting on
  // `coarse`, the dense filter over a coarse grid of the same map, uniform.
  // `model` is the fine grid's sensor model (its tables planned, not cast);
  // `cache` casts the tiles' tables.
  AdaptiveFilter(std::shared_ptr<const GridMap> fine, std::shared_ptr<const SensorModel> model,
                 std::unique_ptr<MarkovFilter> coarse, std::shared_ptr<TileModelCache> cache,
                 const OdometryNoise& noise, const AdaptiveParams& params);

  double Predict(const OdometryIncrement& increment) override;
  ReadingCounts Correct(const std::vector<double>& ranges) override;
  ReadingCounts CorrectBeam(int k, double range) override;
  // The tiles' histograms plus the aggregate's share of every bin.
  std::vector<double> RangeHistogram(int k) override;
  double MixUniform(double epsilon) override;
  double Entropy() override;
  PoseEstimate Estimate() override;
  Result<const Belief*> DenseBelief() override;
  // Returns whether DenseBelief can assemble the fine grid (an error saying why not).
  Status CheckDenseFits() const;
  // Returns the picture grid: cells a whole number of fine cells wide, the
  // fewest that keep both sides within `max_side` cells.
  Result<PictureGrid> MakePictureGrid(int max_side) const;
  // Returns, for each cell of `picture`, the largest value of a fine cell and
  // heading inside it: a belief picture without assembling the fine grid.
  Belief PictureMarginal(const PictureGrid& picture) const;
  // Returns the belief as a sparse file holds it; nullopt while it is on the coarse level.
  std::optional<SparseBeliefData> SparseState() const;
  // Puts the belief on the tiles as `data` holds it (errors name `file`, as
  // SparseBelief::Import); back to the coarse level when it holds no tile.
  Status LoadSparse(const SparseBeliefData& data, const std::string& file);
  // Returns the state a checkpoint keeps.
  AdaptiveCheckpoint SaveCheckpoint() const;
  // Puts the filter back where SaveCheckpoint found it; errors name `file` (a
  // belief of another grid, tiles that do not fit).
  Status RestoreCheckpoint(const AdaptiveCheckpoint& checkpoint, const std::string& file);
  std::string Representation() const override { return "adaptive"; }
  std::string Describe() const override;
  int resets() const override { return resets_; }

  // Returns whether the belief is on the fine tiles now (else on the coarse grid).
  bool tiled() const { return tiled_; }
  const SparseBelief& sparse() const { return sparse_; }
  const MarkovFilter& coarse() const { return *coarse_; }
  MarkovFilter& coarse() { return *coarse_; }
  // Times the belief moved to the tiles, and back to the coarse level.
  int handoffs() const { return handoffs_; }
  int respreads() const { return respreads_; }
  // The most tiles held at once.
  std::size_t peak_tiles() const { return peak_tiles_; }
  // Tiles whose tables were cast so far.
  std::int64_t sparse_casts() const { return cache_->casts(); }

 private:
  // Sensor update by `sensors` reading `ranges`, on the level the belief is on.
  ReadingCounts CorrectBeams(const std::vector<int>& sensors, const std::vector<double>& ranges);
  // Returns what fine cell (it, iy, ix) holds when each cell of `coarse` spreads
  // evenly over the free fine cells it covers.
  float FineValue(const Belief& coarse, int it, int iy, int ix) const;
  // The belief died (no mass left): counts it and starts uniform on the coarse level.
  void RestartUniform();
  // Moves the coarse belief to the tiles when it is concentrated enough.
  void TryHandoff();
  // Moves the tiles and the aggregate back to the coarse grid.
  void Respread();
  // Returns ln of the aggregate's likelihood of `beams`: per beam, the likelihood
  // averaged over the expected bins of every free cell and heading.
  double AggregateLogLikelihood(const std::vector<int>& sensors,
                                const std::vector<double>& ranges) const;

  std::shared_ptr<const GridMap> fine_;
  std::shared_ptr<const SensorModel> model_;
  std::unique_ptr<MarkovFilter> coarse_;
  std::shared_ptr<TileModelCache> cache_;
  CoarseMap cover_;
  SparseBelief sparse_;
  OdometryNoise noise_;
  AdaptiveParams params_;
  std::vector<std::vector<double>> bin_share_;  // per sensor: share of cells per expected bin
  bool tiled_ = false;
  double last_epsilon_ = 0;
  int resets_ = 0;
  int handoffs_ = 0;
  int respreads_ = 0;
  std::size_t peak_tiles_ = 0;
  Belief dense_;  // the last DenseBelief when it had to be assembled
};

}  // namespace amloc

#endif  // AMLOC_ENGINE_ADAPTIVE_ADAPTIVE_FILTER_H_
