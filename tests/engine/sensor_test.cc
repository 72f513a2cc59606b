// The sensor update (eq. 2) and entropy (eq. 3): the likelihood table, the
// expected-range tables against independent ray casts, and single-beam updates
// on a hand-made corridor.
#include <algorithm>
#include <array>
#include <catch2/catch.hpp>
#include <cmath>
#include <memory>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "engine/filter/markov_filter.h"
#include "engine/sensor/beam_model.h"
#include "engine/sensor/range_table.h"
#include "engine/sensor/ray_cast.h"
#include "engine/sensor/sensor_rig.h"
#include "tests/support/backends.h"
#include "tests/support/belief_stats.h"
#include "tests/support/grids.h"
#include "tests/support/worlds.h"

namespace amloc {
namespace {

using test::MakeBackend;

// A 6 m × 2 m corridor (map pixels of 5 cm) with walls 10 cm thick, and on the upper
// wall one obstacle at x ∈ [2, 3) m reaching down to y = 1.5 m. Free space:
// x ∈ [0.1, 5.9), y ∈ [0.1, 1.9) minus the obstacle; mirror-symmetric about
// y = 1 away from the obstacle.
std::shared_ptr<const OccupancyMap> CorridorMap() {
  return test::MapFromPixels(120, 40, 0.05, [](int c, int r) {
    const bool wall = r < 2 || r >= 38 || c < 2 || c >= 118;
    const bool obstacle = c >= 40 && c < 60 && r >= 30;
    return wall || obstacle ? '#' : '.';
  });
}

// A 4 m × 3 m room (5 cm pixels) with a box, a diagonal-ish wall and an unknown patch.
std::shared_ptr<const OccupancyMap> RoomMap() {
  return test::MapFromPixels(80, 60, 0.05, [](int c, int r) {
    char v = '.';
    if (r < 2 || r >= 58 || c < 2 || c >= 78) v = '#';
    if (c >= 20 && c < 30 && r >= 15 && r < 27) v = '#';  // box
    if (c >= 50 && c < 53 && r >= 30 + (c - 50) * 4 && r < 50) v = '#';
    if (c >= 60 && c < 70 && r >= 5 && r < 12) v = '?';          // unknown patch
    if (std::abs(c - r - 20) <= 1 && c > 35 && c < 50) v = '#';  // a diagonal wall
    return v;
  });
}

// Returns a laser of `beams` with 0.1 m range bins out to `max_range`.
SensorRig LaserRig(std::vector<BeamMount> beams, double max_range) {
  SensorRig rig;
  rig.kind = SensorKind::kLaser;
  rig.beams = std::move(beams);
  rig.binning = RangeBinning{0.1, max_range};
  return rig;
}

SensorRig OneBeamLaser() { return LaserRig({BeamMount{Pose2{0, 0, 0}, 0.0}}, 8.0); }

TEST_CASE("LikelihoodTable: every column sums to 1 and peaks at its own bin") {
  struct Case {
    RangeBinning binning;
    BeamModelParams params;
  };
  BeamModelParams sharp;
  sharp.hit_sigma = 0.05;
  sharp.weight_short = 0.3;
  for (const Case& c :
       {Case{RangeBinning{0.1, 6.5}, BeamModelParams()},
        Case{RangeBinning{0.1, 20.0}, BeamModelParams()}, Case{RangeBinning{0.05, 4.0}, sharp}}) {
    const LikelihoodTable table(c.binning, c.params);
    const int n = c.binning.num_bins();
    REQUIRE(table.num_bins() == n);
    INFO("bins " << n << " hit sigma " << c.params.hit_sigma);
    for (int d = 0; d < n; ++d) {
      double sum = 0;
      int peak = 0;
      for (int s = 0; s < n; ++s) {
        CHECK(table.Probability(s, d) > 0);
        sum += table.Probability(s, d);
        if (table.Probability(s, d) > table.Probability(peak, d)) peak = s;
        CHECK(table.LogRow(s)[d] == Approx(std::log(table.Probability(s, d))).epsilon(1e-6));
      }
      CHECK(sum == Approx(1).epsilon(1e-9));
      CHECK(peak == d);
    }
  }
}

TEST_CASE("Uniform belief: entropy is log(free cells · angle bins)") {
  const std::string name = GENERATE(as<std::string>(), "reference", "cpu1", "cpu2");
  INFO("backend " << name);
  auto grid_map = std::make_shared<GridMap>(test::MakeGridMap(CorridorMap(), 0.1, 36));
  const GridGeometry& g = grid_map->geometry;
  std::size_t counted = 0;
  for (int iy = 0; iy < g.ny(); ++iy) {
    for (int ix = 0; ix < g.nx(); ++ix) counted += grid_map->IsFree(ix, iy);
  }
  // 58 × 18 free cells minus the obstacle's 10 × 4.
  CHECK(counted == 58 * 18 - 10 * 4);
  REQUIRE(grid_map->free_cells == counted);
  auto model =
      std::make_shared<SensorModel>(BuildSensorModel(*grid_map, OneBeamLaser(), BeamModelParams()));
  MarkovFilter filter(grid_map, model, MakeBackend(name, model->tables, grid_map->free),
                      OdometryNoise());
  CHECK(filter.Entropy() == Approx(std::log(static_cast<double>(counted) * 36)).epsilon(1e-6));
  CHECK(test::Mass(filter.belief()) == Approx(1).epsilon(1e-6));
}

// A random sensor-update world: `geometry` with about 80% of its cells free,
// `num_tables` random tables of 0.1 m bins to 6.5 m for `num_beams` beams, and
// backend `name` holding a random belief; the seeds are seed, seed + 1, seed + 2.
struct RandomUpdate {
  RandomUpdate(const std::string& name, const GridGeometry& geometry, int num_tables, int num_beams,
               std::uint32_t seed)
      : g(geometry),
        mask(test::RandomMask(g, 0.8, seed)),
        tables(test::RandomTables(g, mask, binning, num_tables, num_beams, seed + 1)),
        backend(MakeBackend(name, tables, mask)),
        before(test::RandomBelief(g, mask, seed + 2)) {
    backend->SetBelief(before);
  }

  // Returns beam k of the tables with the log-likelihood row `log_row`.
  BeamLikelihood Beam(int k, const float* log_row) const {
    return {tables->beam_table[k], tables->beam_offset[k], log_row};
  }

  GridGeometry g;
  AlignedBuffer<std::uint8_t> mask;
  RangeBinning binning{0.1, 6.5};
  std::shared_ptr<const RangeTableSet> tables;
  std::unique_ptr<FilterBackend> backend;
  Belief before;
};

TEST_CASE("Sensor update: a constant likelihood leaves the belief unchanged") {
  const std::string name = GENERATE(as<std::string>(), "reference", "cpu1", "cpu2");
  INFO("backend " << name);
  const RandomUpdate u(name, test::MakeGeometry(37, 23, 12, 0.1), 2, 5, 1);
  const std::vector<float> flat(u.binning.num_bins(), -2.3f);
  std::vector<BeamLikelihood> beams;
  for (int k = 0; k < 5; ++k) beams.push_back(u.Beam(k, flat.data()));
  const UpdateResult r = u.backend->ApplyBeams(beams);
  CHECK(r.mass_kept == Approx(1).epsilon(1e-5));
  CHECK(test::MaxRelativeDifference(u.before, u.backend->GetBelief()) < 1e-6);
}

TEST_CASE("Sensor update: Bel' ∝ Bel · Π exp(log P(s_k | d_k)) cell by cell") {
  const std::string name = GENERATE(as<std::string>(), "reference", "cpu1", "cpu2");
  INFO("backend " << name);
  const RandomUpdate u(name, test::MakeGeometry(29, 17, 10, 0.1), 3, 7, 4);
  const GridGeometry& g = u.g;
  const LikelihoodTable likelihood(u.binning, BeamModelParams());
  const int readings[7] = {3, 10, 65, 0, 22, 22, 40};
  std::vector<BeamLikelihood> beams;
  for (int k = 0; k < 7; ++k) beams.push_back(u.Beam(k, likelihood.LogRow(readings[k])));
  u.backend->ApplyBeams(beams);
  Belief expected(g);
  double total = 0;
  for (int it = 0; it < g.ntheta(); ++it) {
    for (int iy = 0; iy < g.ny(); ++iy) {
      for (int ix = 0; ix < g.nx(); ++ix) {
        double p = u.before.At(it, iy, ix);
        for (int k = 0; k < 7; ++k)
          p *= likelihood.Probability(readings[k], u.tables->ExpectedBin(k, it, iy, ix));
        expected.At(it, iy, ix) = static_cast<float>(p);
        total += p;
      }
    }
  }
  for (int it = 0; it < g.ntheta(); ++it) {
    for (int iy = 0; iy < g.ny(); ++iy) {
      for (int ix = 0; ix < g.nx(); ++ix) expected.At(it, iy, ix) /= static_cast<float>(total);
    }
  }
  CHECK(test::MaxRelativeDifference(expected, u.backend->GetBelief()) < 1e-5);
}

// Calls visit(k, it, iy, ix, pose) for each of `beams` of `rig` at every cell of
// `grid_map` and every heading bin it, `pose` being the beam's pose when the robot
// stands at the cell's centre facing bin it.
template <typename Visit>
void ForEachSensorPose(const GridMap& grid_map, const SensorRig& rig, const std::vector<int>& beams,
                       const Visit& visit) {
  const GridGeometry& g = grid_map.geometry;
  for (int k : beams) {
    const Pose2& m = rig.beams[k].mount;
    for (int it = 0; it < g.ntheta(); ++it) {
      const double heading = g.BinTheta(it);
      const double c = std::cos(heading), s = std::sin(heading);
      for (int iy = 0; iy < g.ny(); ++iy) {
        for (int ix = 0; ix < g.nx(); ++ix) {
          visit(k, it, iy, ix,
                Pose2{g.CellCenterX(ix) + c * m.x - s * m.y, g.CellCenterY(iy) + s * m.x + c * m.y,
                      heading + m.theta});
        }
      }
    }
  }
}

// The range-table tests use 15 cm cells on 5 cm pixels, so cell centres sit on pixel
// centres: an axis-parallel ray from a centre never runs along a pixel boundary,
// where the pixel it traverses would hang on the sign of a 1e-16 sine.
TEST_CASE("RangeTable: laser bins agree with an independent ray cast from each cell centre") {
  auto grid_map = test::MakeGridMap(RoomMap(), 0.15, 18);
  const GridGeometry& g = grid_map.geometry;
  // Two beams one bin apart share a table; an off-bin angle and an off-centre mount do not.
  const SensorRig rig =
      LaserRig({BeamMount{Pose2{0, 0, 0}, 0}, BeamMount{Pose2{0, 0, g.theta_res()}, 0},
                BeamMount{Pose2{0, 0, 0.3}, 0}, BeamMount{Pose2{0.15, -0.05, -1.0}, 0}},
               5.0);
  const RangeTableSet set = BuildRangeTables(grid_map, rig);
  CHECK(set.tables.size() == 3);
  CHECK(set.beam_table[0] == set.beam_table[1]);
  CHECK(set.beam_offset[1] == (set.beam_offset[0] + 1) % 18);
  long compared = 0, exact = 0, not_free_nonzero = 0, short_of_max = 0;
  ForEachSensorPose(grid_map, rig, {0, 1, 2, 3}, [&](int k, int it, int iy, int ix, Pose2 p) {
    const int bin = set.ExpectedBin(k, it, iy, ix);
    if (!grid_map.IsFree(ix, iy)) {
      not_free_nonzero += bin != 0;
      return;
    }
    const double range = CastRay(*grid_map.map, p.x, p.y, p.theta, 5.0);
    const int want = rig.binning.BinOf(range);
    ++compared;
    exact += bin == want;
    short_of_max += want < rig.binning.max_bin();
    INFO("sensor " << k << " cell (" << it << ", " << iy << ", " << ix << ") range " << range);
    CHECK(std::abs(bin - want) <= 1);
  });
  CHECK(not_free_nonzero == 0);
  CHECK(compared > 4000);
  CHECK(short_of_max > compared / 2);  // the casts mostly hit something
  CHECK(exact >= compared - compared / 500);
}

TEST_CASE("RangeTable: a sonar's cone minimum is at most its centre ray") {
  auto grid_map = test::MakeGridMap(RoomMap(), 0.15, 24);
  const SensorRig rig = MakeSonarRing(SonarRingSpec());
  const RangeTableSet set = BuildRangeTables(grid_map, rig);
  // 24 radial sonars 15° apart on 15° bins: one shared table, offsets 0 … 23.
  REQUIRE(set.tables.size() == 1);
  for (int k = 0; k < 24; ++k) CHECK(set.beam_offset[k] == k);
  long compared = 0, shorter = 0;
  ForEachSensorPose(grid_map, rig, {0, 5, 10, 15, 20}, [&](int k, int it, int iy, int ix, Pose2 p) {
    if (!grid_map.IsFree(ix, iy)) return;
    // Ranges here often fall exactly on a bin edge (whole pixels away), where
    // rounding may tip either way: allow for that.
    const int centre =
        rig.binning.BinOf(CastRay(*grid_map.map, p.x, p.y, p.theta, rig.binning.max_range) + 1e-6);
    const int bin = set.ExpectedBin(k, it, iy, ix);
    ++compared;
    shorter += bin < centre;
    INFO("sensor " << k << " cell (" << it << ", " << iy << ", " << ix << ")");
    CHECK(bin <= centre);
  });
  CHECK(compared > 1000);
  CHECK(shorter > compared / 20);  // the cone does see more than the axis
}

// 10 cm cells on 5 cm pixels put every cell centre on a pixel corner, where a ray
// at 45° goes either way on the last bit of its origin: a window's table must be
// cast from the whole grid's cell centres to read the same bins.
TEST_CASE("RangeTable: a window's bins are the whole grid's, bit for bit") {
  auto grid_map = test::MakeGridMap(RoomMap(), 0.1, 72);
  const GridGeometry& g = grid_map.geometry;
  const SensorRig rig =
      LaserRig({BeamMount{Pose2{0, 0, 0}, 0}, BeamMount{Pose2{0.1, 0.02, 0.5}, 0}}, 5.0);
  const RangeTableSet whole = BuildRangeTables(grid_map, rig);
  long compared = 0, different = 0;
  for (auto [x0, y0, width, height] :
       {std::array<int, 4>{16, 0, 16, 16}, {16, 16, 16, 16}, {5, 7, 11, 13}, {32, 16, 16, 16}}) {
    const GridGeometry window =
        GridGeometry::Create(g.CellCenterX(x0) - g.xy_res() / 2, g.CellCenterY(y0) - g.xy_res() / 2,
                             g.xy_res(), width, height, g.ntheta())
            .value();
    const RangeTableSet part = BuildWindowRangeTables(grid_map, rig, window, x0, y0);
    REQUIRE(part.tables.size() == whole.tables.size());
    for (std::size_t t = 0; t < part.tables.size(); ++t) {
      for (int it = 0; it < g.ntheta(); ++it) {
        for (int iy = 0; iy < height; ++iy) {
          for (int ix = 0; ix < width; ++ix) {
            if (!grid_map.IsFree(x0 + ix, y0 + iy)) continue;
            ++compared;
            different += part.tables[t].BinAt(window.Index(it, iy, ix)) !=
                         whole.tables[t].BinAt(g.Index(it, y0 + iy, x0 + ix));
          }
        }
      }
    }
  }
  CHECK(compared > 50000);
  CHECK(different == 0);
}

// The filter with all its mass on two mirror poses of the corridor, half each.
struct MirrorSetup {
  std::shared_ptr<GridMap> grid_map;
  std::unique_ptr<MarkovFilter> filter;
  int ix = 0, iy_a = 0, iy_b = 0;
  static constexpr int kUp = 9, kDown = 27;  // 90° and 270° with 36 bins
};

MirrorSetup Mirror(const std::string& backend, double x) {
  MirrorSetup m;
  m.grid_map = std::make_shared<GridMap>(test::MakeGridMap(CorridorMap(), 0.1, 36));
  const GridGeometry& g = m.grid_map->geometry;
  auto model = std::make_shared<SensorModel>(
      BuildSensorModel(*m.grid_map, OneBeamLaser(), BeamModelParams()));
  m.filter = std::make_unique<MarkovFilter>(
      m.grid_map, model, MakeBackend(backend, model->tables, m.grid_map->free), OdometryNoise());
  // A at y = 0.75 facing up, B at y = 1.25 facing down: mirror images about y = 1.
  m.ix = g.ColumnOf(x);
  m.iy_a = g.RowOf(0.75);
  m.iy_b = g.RowOf(1.25);
  REQUIRE(g.CellCenterY(m.iy_a) == Approx(0.75));
  REQUIRE(g.CellCenterY(m.iy_b) == Approx(1.25));
  Belief b(g);
  b.At(MirrorSetup::kUp, m.iy_a, m.ix) = 0.5f;
  b.At(MirrorSetup::kDown, m.iy_b, m.ix) = 0.5f;
  m.filter->SetBelief(b);
  return m;
}

TEST_CASE("One beam disambiguates two mirror poses in a corridor") {
  const std::string name = GENERATE(as<std::string>(), "reference", "cpu2");
  INFO("backend " << name);
  SECTION("below the obstacle: A sees it at 0.75 m, B the far wall at 1.15 m") {
    MirrorSetup m = Mirror(name, 2.55);
    const RangeTableSet& tables = *m.filter->model().tables;
    REQUIRE(tables.ExpectedBin(0, MirrorSetup::kUp, m.iy_a, m.ix) == 7);
    REQUIRE(tables.ExpectedBin(0, MirrorSetup::kDown, m.iy_b, m.ix) == 11);
    const ReadingCounts counts = m.filter->CorrectBeam(0, 0.75);
    CHECK(counts.used == 1);
    const Belief& b = m.filter->belief();
    const double a = b.At(MirrorSetup::kUp, m.iy_a, m.ix);
    const double mirror = b.At(MirrorSetup::kDown, m.iy_b, m.ix);
    const LikelihoodTable& lt = m.filter->model().likelihood;
    CHECK(a + mirror == Approx(1).epsilon(1e-6));
    CHECK(a / mirror == Approx(lt.Probability(7, 7) / lt.Probability(7, 11)).epsilon(1e-4));
    CHECK(a > 0.85);
    CHECK(mirror < 0.15);
    const PoseEstimate estimate = m.filter->Estimate();
    CHECK(estimate.cell_iy == m.iy_a);
    CHECK(estimate.cell_it == MirrorSetup::kUp);
  }
  SECTION("the same beam seeing the symmetric walls leaves both modes equal") {
    MirrorSetup m = Mirror(name, 4.55);
    const RangeTableSet& tables = *m.filter->model().tables;
    REQUIRE(tables.ExpectedBin(0, MirrorSetup::kUp, m.iy_a, m.ix) == 11);
    REQUIRE(tables.ExpectedBin(0, MirrorSetup::kDown, m.iy_b, m.ix) == 11);
    m.filter->CorrectBeam(0, 1.15);
    const Belief& b = m.filter->belief();
    CHECK(b.At(MirrorSetup::kUp, m.iy_a, m.ix) == Approx(0.5).epsilon(1e-6));
    CHECK(b.At(MirrorSetup::kDown, m.iy_b, m.ix) == Approx(0.5).epsilon(1e-6));
  }
  SECTION("readings that are no readings are skipped and counted") {
    MirrorSetup m = Mirror(name, 2.55);
    CHECK(m.filter->CorrectBeam(0, std::nan("")).not_finite == 1);
    CHECK(m.filter->CorrectBeam(0, -1.0).non_positive == 1);
    CHECK(m.filter->CorrectBeam(0, 9.0).beyond_max == 1);
    CHECK(m.filter->belief().At(MirrorSetup::kUp, m.iy_a, m.ix) == 0.5f);
  }
}

}  // namespace
}  // namespace amloc
