// The tiles of the adaptive belief do what the dense grid does: each update,
// cell by cell, on a belief the two hold alike; the entropy and the estimate of
// S + r·U; the thread count changes no bit.
#include "engine/adaptive/sparse_belief.h"

#include <tbb/task_arena.h>

#include <catch2/catch.hpp>
#include <cmath>
#include <cstring>
#include <random>

#include "engine/app/belief_files.h"
#include "engine/filter/markov_filter.h"
#include "engine/world/world.h"
#include "tests/support/belief_stats.h"
#include "tests/support/worlds.h"

namespace amloc {
namespace {

// A 9 m × 7 m floor of rooms at 0.05 m per pixel: walls every 3 m with doors, and pillars.
std::shared_ptr<const OccupancyMap> RoomsMap() {
  return test::MapFromPixels(180, 140, 0.05, [](int c, int r) {
    if (c < 2 || r < 2 || c >= 178 || r >= 138) return '#';
    const bool wall_x = c % 60 < 3 && !(r % 70 > 30 && r % 70 < 50);
    const bool wall_y = r % 70 < 3 && !(c % 60 > 20 && c % 60 < 40);
    const bool pillar = (c + 3 * r) % 97 < 4 && r % 23 < 4;
    return wall_x || wall_y || pillar ? '#' : '.';
  });
}

struct Fixture {
  std::shared_ptr<const GridMap> grid_map;
  std::shared_ptr<const SensorModel> model;
  std::unique_ptr<MarkovFilter> dense;
  std::shared_ptr<TileModelCache> cache;

  Fixture() {
    grid_map = std::make_shared<const GridMap>(test::MakeGridMap(RoomsMap(), 0.1, 36));
    WorldOptions options;
    options.backend.kind = BackendKind::kCpu;
    const SensorRig rig = RigOfOptions(options, "").value();
    World world = BuildWorld(grid_map, rig, options).value();
    model = world.model;
    dense = MakeFilter(world, options, {});
    cache = std::make_shared<TileModelCache>(grid_map, rig, 1ull << 30);
  }
};

// Returns a belief with a few blobs of mass over free cells (normalised), zero elsewhere.
Belief Blobs(const GridMap& grid_map, std::uint32_t seed) {
  const GridGeometry& g = grid_map.geometry;
  Belief b(g);
  std::mt19937 random(seed);
  std::uniform_real_distribution<double> unit(0, 1);
  double total = 0;
  for (int blob = 0; blob < 3; ++blob) {
    const double cx = unit(random) * g.nx(), cy = unit(random) * g.ny();
    const int ct = static_cast<int>(unit(random) * g.ntheta());
    for (int it = 0; it < g.ntheta(); ++it) {
      const int dt = std::min(std::abs(it - ct), g.ntheta() - std::abs(it - ct));
      for (int iy = 0; iy < g.ny(); ++iy) {
        for (int ix = 0; ix < g.nx(); ++ix) {
          const double d2 = (ix - cx) * (ix - cx) + (iy - cy) * (iy - cy);
          if (!grid_map.IsFree(ix, iy) || d2 > 64 || dt > 3) continue;
          b.At(it, iy, ix) = static_cast<float>(std::exp(-d2 / 8 - dt) * (0.5 + unit(random)));
          total += b.At(it, iy, ix);
        }
      }
    }
  }
  for (std::size_t i = 0; i < g.padded_size(); ++i) b.data()[i] /= static_cast<float>(total);
  return b;
}

// Returns −Σ p ln p of a dense belief, in double.
double DenseEntropy(const Belief& b) {
  double h = 0;
  for (std::size_t i = 0; i < b.geometry().padded_size(); ++i) {
    const double p = b.data()[i];
    if (p > 0) h -= p * std::log(p);
  }
  return h;
}

TEST_CASE("Tiles update as the dense grid does, cell by cell") {
  Fixture f;
  const Belief start = Blobs(*f.grid_map, 7);
  SparseBelief sparse(f.cache);
  sparse.LoadDense(start);
  f.dense->SetBelief(start);
  CHECK(test::MaxRelativeDifference(sparse.ToDense(), f.dense->belief()) == 0);

  const OdometryNoise noise;
  // Forward, sideways and turning, far enough to cross tile borders.
  for (const OdometryIncrement& step :
       {OdometryIncrement{0.3, 0.8, -0.2}, OdometryIncrement{-1.2, 0.4, 0.5},
        OdometryIncrement{0.0, 2.1, 0.0}}) {
    f.dense->Predict(step);
    sparse.ApplyMotion(PlanMotion(step, noise, f.grid_map->geometry));
    CHECK(test::MaxRelativeDifference(sparse.ToDense(), f.dense->belief()) < 1e-5);
    std::vector<int> sensors(f.model->rig.beams.size());
    std::vector<double> ranges(sensors.size());
    for (std::size_t k = 0; k < sensors.size(); ++k) {
      sensors[k] = static_cast<int>(k);
      ranges[k] = 0.5 + 0.37 * static_cast<double>(k % 7);
    }
    f.dense->Correct(ranges);
    ReadingCounts counts;
    sparse.ApplyBeams(ReadingLikelihoods(*f.model, sensors, ranges, counts), 0);
    CHECK(test::MaxRelativeDifference(sparse.ToDense(), f.dense->belief()) < 1e-5);
  }
  CHECK(sparse.sparse_mass() == Approx(1).epsilon(1e-6));

  SECTION("the estimate is the dense one") {
    const PoseEstimate a = sparse.Estimate(), b = f.dense->Estimate();
    CHECK(a.cell_ix == b.cell_ix);
    CHECK(a.cell_iy == b.cell_iy);
    CHECK(a.cell_it == b.cell_it);
    CHECK(a.pose.x == Approx(b.pose.x).margin(1e-6));
    CHECK(a.pose.y == Approx(b.pose.y).margin(1e-6));
    CHECK(a.mode_mass == Approx(b.mode_mass).epsilon(1e-5));
  }
  SECTION("released tiles and the recovery share go to the aggregate, exactly counted") {
    sparse.MixUniform(0.1);
    const int released = sparse.ReleaseBelow(1e-3);
    CHECK(released > 0);
    CHECK(sparse.sparse_mass() + sparse.remainder() == Approx(1).epsilon(1e-6));
    CHECK(sparse.remainder() > 0.1);
    // The entropy of S + r·U is that of the dense belief it stands for.
    const Belief whole = sparse.ToDense();
    CHECK(sparse.Entropy() == Approx(DenseEntropy(whole)).epsilon(1e-5));
  }
}

TEST_CASE("The aggregate's share follows its likelihood") {
  Fixture f;
  SparseBelief sparse(f.cache);
  sparse.LoadDense(Blobs(*f.grid_map, 3));
  sparse.MixUniform(0.5);  // half the mass in the aggregate
  std::vector<int> sensors{0};
  std::vector<double> ranges{1.0};
  ReadingCounts counts;
  const auto beams = ReadingLikelihoods(*f.model, sensors, ranges, counts);
  // An aggregate that explains the reading far better than any cell takes the mass.
  sparse.ApplyBeams(beams, 50.0);
  CHECK(sparse.remainder() > 0.999);
  CHECK(sparse.sparse_mass() + sparse.remainder() == Approx(1).epsilon(1e-6));
}

TEST_CASE("A sparse file's belief comes back as it was, and as a dense array") {
  Fixture f;
  SparseBelief sparse(f.cache);
  sparse.LoadDense(Blobs(*f.grid_map, 5));
  sparse.MixUniform(0.2);
  const SparseBeliefData data = sparse.Export();
  CHECK(data.tiles.size() == sparse.tiles().size());
  CHECK(data.remainder == Approx(0.2));

  SparseBelief back(f.cache);
  REQUIRE(back.Import(data, "s.npy").ok());
  CHECK(test::MaxRelativeDifference(back.ToDense(), sparse.ToDense()) < 1e-6);
  CHECK(back.remainder() == Approx(sparse.remainder()));
  const Belief dense = DenseFromSparse(data, *f.grid_map, 1ull << 30, "s.npy").value();
  CHECK(test::MaxRelativeDifference(dense, sparse.ToDense()) < 1e-6);

  SECTION("refused: another grid, a dense array over the limit") {
    SparseBeliefData other = data;
    other.geometry = test::MakeGridMap(RoomsMap(), 0.1, 72).geometry;
    CHECK(back.Import(other, "s.npy").error().field == "shape");
    CHECK(DenseFromSparse(other, *f.grid_map, 1ull << 30, "s.npy").error().field == "shape");
    CHECK(DenseFromSparse(data, *f.grid_map, 1000, "s.npy").error().field == "shape");
  }
}

TEST_CASE("A checkpoint's restore puts back every bit, and later updates match") {
  Fixture f;
  SparseBelief sparse(f.cache);
  sparse.LoadDense(Blobs(*f.grid_map, 7));
  sparse.MixUniform(0.1);
  const MotionPlan plan =
      PlanMotion(OdometryIncrement{0.3, 0.4, -0.2}, OdometryNoise(), f.grid_map->geometry);
  sparse.ApplyMotion(plan);  // slice masses kept by scaling, not recounted
  SparseBelief back(f.cache);
  REQUIRE(back.Restore(sparse.Export(), sparse.SliceMasses(), "c.json").ok());
  CHECK(back.SliceMasses() == sparse.SliceMasses());
  CHECK(back.remainder() == sparse.remainder());
  sparse.ApplyMotion(plan);
  back.ApplyMotion(plan);
  const SparseBeliefData a = sparse.Export(), b = back.Export();
  REQUIRE(a.tiles.size() == b.tiles.size());
  CHECK(std::memcmp(a.values.data(), b.values.data(), a.values.size() * sizeof(float)) == 0);
  CHECK(back.SliceMasses() == sparse.SliceMasses());
  CHECK(back.remainder() == sparse.remainder());

  SECTION("refused: slice masses that do not match the tiles") {
    std::vector<double> masses = sparse.SliceMasses();
    masses.pop_back();
    CHECK(back.Restore(sparse.Export(), masses, "c.json").error().field == "slice_masses");
  }
}

TEST_CASE("Tile updates are bit-identical on one thread and on all") {
  Fixture f;
  auto run = [&](int threads) {
    SparseBelief sparse(f.cache);
    tbb::task_arena arena(threads);
    Belief out;
    arena.execute([&] {
      sparse.LoadDense(Blobs(*f.grid_map, 11));
      sparse.MixUniform(0.05);
      const OdometryIncrement step{0.2, 1.3, 0.1};
      sparse.ApplyMotion(PlanMotion(step, OdometryNoise(), f.grid_map->geometry));
      std::vector<int> sensors{0, 5, 11};
      std::vector<double> ranges{1.2, 2.5, 0.7};
      ReadingCounts counts;
      sparse.ApplyBeams(ReadingLikelihoods(*f.model, sensors, ranges, counts), -3.0);
      out = sparse.ToDense();
    });
    return std::make_pair(std::move(out), sparse.Entropy());
  };
  const auto one = run(1), all = run(2);
  CHECK(test::MaxRelativeDifference(one.first, all.first) == 0);
  CHECK(one.second == all.second);
}

}  // namespace
}  // namespace amloc
