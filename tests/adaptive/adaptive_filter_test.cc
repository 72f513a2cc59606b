// The adaptive belief against the dense one on the real Intel log: the same
// estimates within a cell, a first fix no later, a bounded total-variation
// distance; a coarse level coarser than the grid still localizes; a kidnapped
// robot comes back through the aggregate.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <string>
#include <vector>

#include "engine/app/localize_filter.h"
#include "engine/app/localize_run.h"
#include "engine/app/log_input.h"
#include "engine/app/representation_comparison.h"
#include "engine/log/log_surgery.h"
#include "engine/log/scan_reader.h"
#include "tests/support/files.h"
#include "tests/support/intel.h"
#include "tests/support/temp_dir.h"

namespace amloc {
namespace {

TEST_CASE("Adaptive and dense agree on the Intel log") {
  LocalizeOptions options = test::IntelLaserOptions(test::IntelLogPath(), 0.2, 72);
  const RepresentationComparison c = CompareRepresentations(options, {1, 2, 5, 10}).value();
  REQUIRE(c.steps.size() == 60);
  CHECK(c.level.xy_factor == 1);  // the grid fits: the coarse level is the grid itself
  CHECK(c.handoffs >= 1);
  CHECK(c.steps.back().tiled);
  for (const RepresentationStep& s : c.steps) {
    INFO("update " << s.step);
    CHECK(s.estimate_distance_m <= 0.2);  // within one cell
    // The handoff leaves 1e-12 of the mass to the aggregate; the tiles then do what
    // the dense grid does, from the same tables bit for bit.
    if (s.total_variation) CHECK(*s.total_variation < 1e-6);
  }
  REQUIRE(c.dense.first_within_step);
  REQUIRE(c.adaptive.first_within_step);
  CHECK(*c.adaptive.first_within_step <= *c.dense.first_within_step);
}

TEST_CASE("A coarse level coarser than the grid localizes on the Intel log") {
  LocalizeOptions options = test::IntelLaserOptions(test::IntelLogPath(), 0.1, 72);
  options.world.representation = Representation::kAdaptive;
  // Half of 40 MB for the coarse level: the 0.1 m grid (13 M cells) does not fit it.
  options.world.memory_limit_bytes = 40ull << 20;
  const LocalizeSummary s = RunLocalize(options, {}).value();
  CHECK(s.representation.name == "adaptive");
  CHECK(s.representation.coarse_xy_res_m > 0.1);
  CHECK(s.representation.handoffs >= 1);
  REQUIRE(s.metrics.first_within_step);
  CHECK(*s.metrics.first_within_step <= 10);
  CHECK(s.metrics.fraction_within_after_first.value_or(0) > 0.9);
}

// Returns the fine grid's belief as the adaptive filter holds it: the tiles and
// aggregate, or each coarse cell's mass spread evenly over its free fine cells.
Belief FineBelief(AdaptiveFilter& filter, const GridMap& fine) {
  if (filter.tiled()) return filter.sparse().ToDense();
  const GridMap& coarse_map = filter.coarse().grid_map();
  const CoarseMap cover(fine, coarse_map);
  const Belief& coarse = filter.coarse().belief();
  const GridGeometry& g = fine.geometry;
  Belief out(g);
  for (int it = 0; it < g.ntheta(); ++it) {
    for (int iy = 0; iy < g.ny(); ++iy) {
      for (int ix = 0; ix < g.nx(); ++ix) {
        const int cx = cover.Column(ix), cy = cover.Row(iy), ct = cover.Bin(it);
        if (!fine.IsFree(ix, iy) || cx < 0 || cy < 0 || cover.FineCells(ct, cy, cx) == 0) continue;
        out.At(it, iy, ix) =
            static_cast<float>(coarse.At(ct, cy, cx) / cover.FineCells(ct, cy, cx));
      }
    }
  }
  return out;
}

// Returns, per picture cell, the largest value of `dense` over θ and the fine
// cells that `picture` puts in it.
Belief BlockMax(const Belief& dense, const PictureGrid& picture) {
  const GridGeometry& g = dense.geometry();
  Belief out(picture.grid_map->geometry);
  for (int it = 0; it < g.ntheta(); ++it) {
    for (int iy = 0; iy < g.ny(); ++iy) {
      for (int ix = 0; ix < g.nx(); ++ix) {
        const int px = picture.cover.Column(ix), py = picture.cover.Row(iy);
        if (px < 0 || py < 0) continue;
        out.At(0, py, px) = std::max(out.At(0, py, px), dense.At(it, iy, ix));
      }
    }
  }
  return out;
}

TEST_CASE("A picture of the adaptive belief is the block maximum of the fine grid") {
  LocalizeOptions options = test::IntelLaserOptions(test::IntelLogPath(), 0.2, 36);
  options.world.representation = Representation::kAdaptive;
  options.world.memory_limit_bytes = 6ull << 20;  // a coarse level of 0.4 m or coarser
  const std::shared_ptr<const GridMap> grid =
      BuildWorldGrid(LoadWorldMap(options.world).value(), options.world).value();
  ScanReader reader = OpenLogInput(options.input, options.world.sensor).value();
  const ScanEvent first = *reader.Next().value();
  const SensorRig rig = RigForScan(first, options.world.sonar, options.world.laser).value();
  LocalizeFilter run = BuildLocalizeFilter(grid, rig, options.world, {}, {}).value();
  AdaptiveFilter& filter = *run.adaptive;
  REQUIRE(run.level.xy_factor > 1);
  const PictureGrid picture = filter.MakePictureGrid(grid->geometry.nx() / 3).value();
  REQUIRE(picture.grid_map->geometry.nx() <= grid->geometry.nx() / 3);
  Pose2 odom = first.odom;
  filter.Correct(ReadingsInRigOrder(rig, first));
  // On the coarse level, on the tiles, and on the tiles beside an aggregate share
  // (recovery mixing), which the picture shows wherever a free fine cell lies.
  for (int stage = 0; stage < 3; ++stage) {
    const bool tiled = stage > 0;
    for (int step = 0; filter.tiled() != tiled && step < 50; ++step) {
      const std::optional<ScanEvent> scan = reader.Next().value();
      REQUIRE(scan);
      filter.Predict(IncrementBetween(odom, scan->odom));
      filter.Correct(ReadingsInRigOrder(rig, *scan));
      odom = scan->odom;
    }
    if (stage == 2) {
      filter.MixUniform(1e-3);
      REQUIRE(filter.sparse().remainder() > 0);
    }
    INFO((stage == 0 ? "on the coarse level" : stage == 1 ? "on the tiles" : "with an aggregate"));
    REQUIRE(filter.tiled() == tiled);
    const Belief shown = filter.PictureMarginal(picture);
    const Belief want = BlockMax(FineBelief(filter, *grid), picture);
    const GridGeometry& pg = picture.grid_map->geometry;
    int compared = 0, differ = 0;
    for (int py = 0; py < pg.ny(); ++py) {
      for (int px = 0; px < pg.nx(); ++px) {
        const double a = shown.At(0, py, px), b = want.At(0, py, px);
        differ += std::fabs(a - b) > 1e-5 * b + 1e-30;
        compared += b > 0;
      }
    }
    CHECK(differ == 0);
    CHECK(compared > 20);
  }
}

TEST_CASE("The adaptive belief recovers a kidnapped robot through its aggregate") {
  test::TempDir dir;
  const std::string log = dir.File("kidnapped.log");
  SpliceSpec splice;
  splice.first_begin = 0;
  splice.first_end = 25;
  splice.second_begin = 35;
  splice.second_end = 60;
  REQUIRE(WriteSplicedLog(test::IntelLogPath(), splice, log).ok());
  LocalizeOptions options = test::IntelLaserOptions(log, 0.25, 36);
  options.world.representation = Representation::kAdaptive;
  options.recovery = 0.05;
  std::vector<double> errors;
  const LocalizeSummary s = RunLocalize(options, [&](const LocalizeProgress& p) {
                              if (p.stage == LocalizeProgress::Stage::kStep)
                                errors.push_back(p.error_xy_m.value_or(1e9));
                            }).value();
  REQUIRE(errors.size() == 50);
  CHECK(errors[24] < 0.5);  // tracked before the kidnap (update 25)
  CHECK(errors[25] > 2.0);  // update 26: carried ~10 m away
  CHECK(s.representation.respreads >= 1);
  int back = -1;
  for (int i = 49; i >= 25 && errors[i] < 0.5; --i) back = i + 1;
  CHECK(back > 0);
  CHECK(back <= 36);  // back within ten updates of the splice, and stays
}

}  // namespace
}  // namespace amloc

namespace amloc {
namespace {

// Returns the `sensor` column of a poses CSV.
std::vector<std::string> SensorColumn(const std::string& path) {
  const std::vector<std::string> lines = test::ReadLines(path);
  const std::vector<std::string> header = test::Split(lines.at(0));
  const auto column = std::find(header.begin(), header.end(), "sensor") - header.begin();
  std::vector<std::string> values;
  for (std::size_t i = 1; i < lines.size(); ++i) values.push_back(test::Split(lines[i]).at(column));
  return values;
}

TEST_CASE("Active sensing on the adaptive belief reads the beams the dense one reads") {
  test::TempDir dir;
  std::vector<std::vector<std::string>> chosen;
  for (Representation representation : {Representation::kDense, Representation::kAdaptive}) {
    LocalizeOptions options = test::IntelLaserOptions(test::IntelLogPath(), 0.2, 72);
    options.world.representation = representation;
    options.sensing = SensingPolicy::kEntropy;
    options.sensing_method = EntropyMethod::kExact;
    options.input.max_steps = 30;
    options.outputs.poses_csv =
        dir.File(std::string(NameOf(representation, kRepresentationNames)) + ".csv");
    const LocalizeSummary s = RunLocalize(options, {}).value();
    CHECK(s.representation.name == NameOf(representation, kRepresentationNames));
    chosen.push_back(SensorColumn(options.outputs.poses_csv));
  }
  REQUIRE(chosen[0].size() == 30);
  REQUIRE(chosen[1].size() == 30);
  int same = 0;
  for (std::size_t i = 0; i < 30; ++i) same += chosen[0][i] == chosen[1][i] ? 1 : 0;
  CHECK(same >= 29);  // the histograms differ only by what the tiles truncated
}

TEST_CASE("The adaptive belief refuses what only the dense one offers, naming the option") {
  LocalizeOptions options = test::IntelLaserOptions(test::IntelLogPath(), 0.2, 72);
  options.world.representation = Representation::kAdaptive;
  options.sensing = SensingPolicy::kEntropy;
  options.sensing_method = EntropyMethod::kGaussian;
  const auto refused = RunLocalize(options, {});
  REQUIRE_FALSE(refused.ok());
  CHECK(refused.error().field == "entropy_method");
  CHECK(refused.error().message.find("{representation} dense") != std::string::npos);
}

}  // namespace
}  // namespace amloc
