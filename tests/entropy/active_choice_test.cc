// Active sensing on a hand-built map: a corridor that looks the same from two
// poses (it is symmetric under a half turn about its centre) except for one
// obstacle beside one of them. With the belief split between the two poses, the
// sensor of least expected entropy is the one sonar that faces that obstacle.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "engine/entropy/entropy_scheduler.h"
#include "tests/support/backends.h"
#include "tests/support/worlds.h"

namespace amloc {
namespace {

// A 7.0 m × 2.4 m corridor (0.1 m pixels, one-pixel walls: 72 × 26 pixels), closed
// at both ends. With `bump`, a 0.1 m wide, 0.4 m deep block stands out of the upper
// wall at x ∈ [1.2, 1.3].
std::shared_ptr<const OccupancyMap> Corridor(bool bump) {
  return test::MapFromPixels(72, 26, 0.1, [bump](int c, int r) {
    const bool wall = r == 0 || r == 25 || c == 0 || c == 71;
    const bool block = bump && c == 12 && r >= 21;
    return wall || block ? '#' : '.';
  });
}

// Hypothesis A: cell (12, 12) facing +x, 1.2 m from the left end, the block 0.6 m
// from its left-facing sonar (number 6, at +90°). Hypothesis B: its image under the
// half turn, cell (59, 13) facing −x, whose sonar 6 faces the bare lower wall 1.0 m
// away. The block is more than 4.5 m from B, beyond the 3 m range.
constexpr int kAx = 12, kAy = 12, kAt = 0;
constexpr int kBx = 59, kBy = 13, kBt = 12;
constexpr int kFacingSonar = 6;

struct World {
  std::shared_ptr<const GridMap> grid_map;
  std::shared_ptr<const SensorModel> model;
  Belief belief;
};

World MakeWorld(bool bump) {
  World w;
  w.grid_map = std::make_shared<GridMap>(test::MakeGridMap(Corridor(bump), 0.1, 24));
  const GridGeometry& g = w.grid_map->geometry;
  REQUIRE(g.nx() == 72);
  REQUIRE(g.ny() == 26);
  SonarRingSpec spec;  // the B21 ring: 24 sonars 15° apart on 15° heading bins
  spec.max_range = 3.0;
  spec.bin_width = 0.1;  // the ranges below are chosen for 10 cm bins
  w.model = std::make_shared<SensorModel>(
      BuildSensorModel(*w.grid_map, MakeSonarRing(spec), BeamModelParams()));
  REQUIRE(w.model->tables->tables.size() == 1);
  w.belief = Belief(g);
  w.belief.At(kAt, kAy, kAx) = 0.5f;
  w.belief.At(kBt, kBy, kBx) = 0.5f;
  return w;
}

EntropyReport Expected(const World& w, bool validate) {
  auto backend = test::MakeBackend("cpu2", w.model->tables, w.grid_map->free);
  backend->SetBelief(w.belief);
  EntropyRequest request;
  request.method = EntropyMethod::kExact;
  request.validate = validate;
  return ComputeExpectedEntropies(*backend, *w.grid_map, *w.model, request);
}

TEST_CASE("corridor without the block: the two poses read alike on every sonar") {
  const World w = MakeWorld(false);
  const RangeTableSet& t = *w.model->tables;
  for (int k = 0; k < 24; ++k) {
    INFO("sonar " << k);
    CHECK(t.ExpectedBin(k, kAt, kAy, kAx) == t.ExpectedBin(k, kBt, kBy, kBx));
  }
  const EntropyReport r = Expected(w, false);
  CHECK(r.prior_entropy == Approx(std::log(2.0)).epsilon(1e-6));
  for (double e : r.expected_entropy) CHECK(e == Approx(std::log(2.0)).epsilon(1e-9));
}

TEST_CASE("active sensing picks the one sonar that faces the only distinguishing obstacle") {
  const World w = MakeWorld(true);
  const RangeTableSet& t = *w.model->tables;
  const RangeBinning& bins = w.model->rig.binning;
  // Only sonar 6 tells the poses apart: it reads the block at 0.6 m from A and the
  // wall at 1.0 m from B.
  for (int k = 0; k < 24; ++k) {
    INFO("sonar " << k);
    const int a = t.ExpectedBin(k, kAt, kAy, kAx), b = t.ExpectedBin(k, kBt, kBy, kBx);
    if (k == kFacingSonar) {
      CHECK(a == bins.BinOf(0.65));
      CHECK(b == bins.BinOf(1.05));
    } else {
      CHECK(a == b);
    }
  }
  const EntropyReport r = Expected(w, true);
  const double ln2 = std::log(2.0);
  CHECK(r.prior_entropy == Approx(ln2).epsilon(1e-6));
  CHECK(r.best == kFacingSonar);
  for (int k = 0; k < 24; ++k) {
    INFO("sonar " << k << ": E[H] " << r.expected_entropy[k]);
    if (k == kFacingSonar) {
      // 0.4 m apart at a 0.15 m hit spread, but only 70 % of readings are hits
      // (short, max-range and random readings keep doubt): measured E[H] 0.433,
      // I = 0.26 nats.
      CHECK(r.expected_entropy[k] < ln2 - 0.2);
    } else {
      CHECK(r.expected_entropy[k] == Approx(ln2).epsilon(1e-9));
    }
  }
  REQUIRE(r.validation.has_value());
  CHECK(r.validation->best_agrees);
  CHECK(r.validation->exhaustive_best == kFacingSonar);
  CHECK(r.validation->max_rel_deviation < 1e-9);

  // Reading that sonar from A does localize: the belief moves to A.
  MarkovFilter filter(w.grid_map, w.model,
                      test::MakeBackend("cpu2", w.model->tables, w.grid_map->free),
                      OdometryNoise());
  filter.SetBelief(w.belief);
  filter.CorrectBeam(kFacingSonar, 0.62);
  CHECK(filter.belief().At(kAt, kAy, kAx) > 0.9f);
  CHECK(filter.Entropy() < 0.35);
}

}  // namespace
}  // namespace amloc
