// The studies over logs on the Intel map (maps/intel) and the first 60 scans of
// the Intel log (tests/data/intel_head.log.gz), at coarse grids: the log–log
// fit, memory refusals with a coarser grid that fits, the resolution sweep's
// outputs, log slicing and splicing, the kidnapped robot with and without
// recovery, and the active-sensing replay.
#include <algorithm>
#include <catch2/catch.hpp>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "engine/app/active_sensing_study.h"
#include "engine/app/resolution_study.h"
#include "engine/eval/statistics.h"
#include "engine/filter/motion_model.h"
#include "engine/log/log_reader.h"
#include "engine/log/log_surgery.h"
#include "engine/log/scan_assembler.h"
#include "engine/log/scan_reader.h"
#include "engine/map/grid_map.h"
#include "engine/map/map_loader.h"
#include "engine/world/memory_budget.h"
#include "tests/support/files.h"
#include "tests/support/intel.h"
#include "tests/support/temp_dir.h"

namespace amloc {
namespace {

using test::TempDir;

const std::string kIntelLog = test::IntelLogPath();
const std::string kIntelMap = test::IntelMapPath();

bool Exists(const std::string& path) { return std::ifstream(path).good(); }

// The scans of a log, in order (their odometry and truth).
std::vector<ScanEvent> ReadScans(const std::string& path) {
  std::vector<ScanEvent> scans;
  auto reader = LogReader::Open(path);
  REQUIRE(reader.ok());
  ScanAssembler assembler(SensorKind::kLaser);
  while (true) {
    auto next = reader.value()->Next();
    REQUIRE(next.ok());
    auto scan = next.value() ? assembler.Add(*next.value()) : assembler.Finish();
    if (scan) scans.push_back(*scan);
    if (!next.value()) break;
  }
  return scans;
}

// Returns the Intel options for `log` at `xy_res` and `angles` on the CPU backend.
LocalizeOptions CoarseIntel(const std::string& log, double xy_res, int angles) {
  LocalizeOptions options = test::IntelLaserOptions(log, xy_res, angles);
  options.world.backend.kind = BackendKind::kCpu;
  return options;
}

TEST_CASE("LogLogSlope fits power laws") {
  CHECK(*LogLogSlope({1, 10, 100}, {3, 30, 300}) == Approx(1.0));
  CHECK(*LogLogSlope({2, 4, 8}, {4, 16, 64}) == Approx(2.0));
  CHECK(*LogLogSlope({1, 10, -5, 100}, {5, 5, 1, 5}) == Approx(0.0).margin(1e-12));
  CHECK_FALSE(LogLogSlope({10, 10}, {1, 2}).has_value());
  CHECK_FALSE(LogLogSlope({}, {}).has_value());
}

TEST_CASE("A refused grid names the memory it needs and a coarser grid that fits") {
  auto map = LoadMap(kIntelMap);
  REQUIRE(map.ok());
  auto shared = std::make_shared<OccupancyMap>(std::move(map).value());
  auto fine = BuildGridMap(shared, 0.1, 360);
  REQUIRE(fine.ok());
  const std::uint64_t limit = 64ull << 20;  // 64 MiB
  const std::uint64_t needed = FilterMemoryBytes(fine.value().geometry, 1, 1);
  REQUIRE(needed > limit);
  Status refused = CheckMemory(fine.value().geometry, needed, limit);
  REQUIRE_FALSE(refused.ok());
  CHECK(refused.error().code == ErrorCode::kRefusedMemory);
  const std::string message = refused.error().Message();
  INFO(message);
  CHECK(message.find("needs") != std::string::npos);
  CHECK(message.find("would fit") != std::string::npos);
  const std::size_t at = message.find("xy_res ");
  REQUIRE(at != std::string::npos);
  const double coarser = std::stod(message.substr(at + 7));
  CHECK(coarser > 0.1);
  auto fits = BuildGridMap(shared, coarser, 360);
  REQUIRE(fits.ok());
  CHECK(FilterMemoryBytes(fits.value().geometry, 1, 1) <= limit);
  CHECK(CheckMemory(fits.value().geometry, FilterMemoryBytes(fits.value().geometry, 1, 1), limit)
            .ok());
}

TEST_CASE("With --representation auto the study runs adaptive where dense would be refused") {
  const TempDir scratch("amloc_study_resolutions_auto");
  ResolutionStudyOptions study;
  study.base = CoarseIntel(kIntelLog, 0.4, 36);
  study.base.input.max_steps = 8;
  study.base.world.memory_limit_bytes = 4ull << 20;  // dense refuses 0.25 m x 36 (7.4 MiB)
  study.base.world.representation = Representation::kAuto;
  study.xy_res = {0.25, 0.5};
  study.angles = {36};
  study.out_dir = scratch.path();
  auto result = RunResolutionStudy(study, {});
  REQUIRE(result.ok());
  const std::vector<ResolutionRow>& rows = result.value().rows;
  REQUIRE(rows.size() == 2);
  CHECK_FALSE(rows[0].refused);
  CHECK(rows[0].representation == "dense");
  CHECK_FALSE(rows[1].refused);
  CHECK(rows[1].representation == "adaptive");
  CHECK(rows[1].steps == 8);
  CHECK(test::ReadBytes(scratch.path() + "/resolutions.csv").find(",ok,adaptive,") !=
        std::string::npos);
}

TEST_CASE("The resolution study writes a row per grid, refusals included, and its plots") {
  const TempDir scratch("amloc_study_resolutions");
  const std::string dir = scratch.path();
  ResolutionStudyOptions study;
  study.base = CoarseIntel(kIntelLog, 0.4, 36);
  study.base.input.max_steps = 8;
  study.base.world.memory_limit_bytes = 4ull << 20;  // 4 MiB: refuses 0.25 m x 36 (7.4 MiB)
  study.xy_res = {0.25, 0.5};
  study.angles = {36, 12};
  study.out_dir = dir;
  int progress_events = 0;
  auto summary = RunResolutionStudy(study, [&](const StudyProgress&) { ++progress_events; });
  REQUIRE(summary.ok());
  CHECK(progress_events > 8);
  const nlohmann::json& grids = summary.value().summary["grids"];
  REQUIRE(grids.size() == 4);
  REQUIRE(summary.value().rows.size() == 4);
  CHECK(summary.value().rows.back().refused);
  int refused = 0;
  double previous_cells = 0;
  for (const auto& g : grids) {
    INFO(g.dump());
    CHECK(g["cells"].get<double>() >= previous_cells);  // smallest first
    previous_cells = g["cells"].get<double>();
    if (g["status"] == "refused") {
      ++refused;
      CHECK(g["note"].get<std::string>().find("would fit") != std::string::npos);
      CHECK(g["memory_mb"].get<double>() > 4);
      CHECK(g["per_update_ms"].is_null());
    } else {
      CHECK(g["memory_mb"].get<double>() <= 4);
      CHECK(g["steps"] == 8);
      CHECK(g["per_update_ms"].get<double>() > 0);
      CHECK(g["peak_rss_mb"].get<double>() > 0);
    }
  }
  CHECK(refused == 1);
  CHECK(grids[0]["status"] == "ok");
  CHECK(grids[0]["xy_res_m"] == 0.5);
  CHECK(grids[0]["angles"] == 12);
  CHECK(grids.back()["status"] == "refused");
  CHECK(grids.back()["xy_res_m"] == 0.25);
  CHECK(grids.back()["angles"] == 36);
  const std::string csv = test::ReadBytes(dir + "/resolutions.csv");
  for (const char* column : {"xy_res_m", "angles", "cells", "memory_mb", "per_update_ms",
                             "converged_step", "fraction_within_after_first", "median_error_xy_m",
                             "first_within_step", "peak_rss_mb", "status", "representation"}) {
    CHECK(csv.substr(0, csv.find('\n')).find(column) != std::string::npos);
  }
  CHECK(std::count(csv.begin(), csv.end(), '\n') == 5);
  CHECK(csv.find(",refused,") != std::string::npos);
  // Memory grows with the cells (less than linearly here: row padding weighs more on small grids).
  CHECK(*summary.value().fits.memory_mb == Approx(0.95).margin(0.15));
  CHECK(summary.value().fits.per_update_ms.has_value());
  CHECK(summary.value().summary["fit"]["memory_mb_vs_cells_slope"].get<double>() ==
        Approx(*summary.value().fits.memory_mb));
  CHECK(Exists(dir + "/time_vs_cells.png"));
  CHECK(Exists(dir + "/memory_vs_cells.png"));
  CHECK(Exists(dir + "/summary.json"));
}

TEST_CASE("WriteLogSlice keeps the scans asked for, with their truth") {
  const TempDir scratch("amloc_study_slice");
  const std::string dir = scratch.path();
  const std::vector<ScanEvent> all = ReadScans(kIntelLog);
  REQUIRE(all.size() == 60);
  REQUIRE(WriteLogSlice(kIntelLog, SensorKind::kLaser, 10, 5, dir + "/slice.log").ok());
  const std::vector<ScanEvent> slice = ReadScans(dir + "/slice.log");
  REQUIRE(slice.size() == 5);
  REQUIRE(slice[0].truth.has_value());
  CHECK(slice[0].truth->x == Approx(all[10].truth->x));
  CHECK(slice[4].odom.y == Approx(all[14].odom.y));
  auto count = CountLogScans(dir + "/slice.log", LogFormat::kAuto, SensorKind::kLaser);
  REQUIRE(count.ok());
  CHECK(count.value() == 5);
}

TEST_CASE("WriteSplicedLog continues the odometry and keeps the real truth") {
  const TempDir scratch("amloc_study_splice");
  const std::string dir = scratch.path();
  const std::vector<ScanEvent> all = ReadScans(kIntelLog);
  REQUIRE(WriteSplicedLog(kIntelLog, SpliceSpec{0, 25, 35, 60}, dir + "/kidnapped.log").ok());
  const std::vector<ScanEvent> spliced = ReadScans(dir + "/kidnapped.log");
  REQUIRE(spliced.size() == 50);
  // Odometry: no jump at the splice (the wheels felt nothing) ...
  CHECK(spliced[25].odom.x == Approx(spliced[24].odom.x).margin(1e-5));
  CHECK(spliced[25].odom.y == Approx(spliced[24].odom.y).margin(1e-5));
  CHECK(spliced[25].odom.theta == Approx(spliced[24].odom.theta).margin(1e-5));
  // ... and the second piece's increments are the original ones.
  const OdometryIncrement original = IncrementBetween(all[40].odom, all[41].odom);
  const OdometryIncrement moved = IncrementBetween(spliced[30].odom, spliced[31].odom);
  CHECK(moved.trans == Approx(original.trans).margin(1e-5));
  CHECK(moved.rot1 == Approx(original.rot1).margin(1e-5));
  CHECK(moved.rot2 == Approx(original.rot2).margin(1e-5));
  // The truth jumps: the robot was carried about 10 m.
  REQUIRE(spliced[25].truth.has_value());
  CHECK(spliced[25].truth->x == Approx(all[35].truth->x));
  CHECK(spliced[25].truth->y == Approx(all[35].truth->y));
  CHECK(PositionDistance(*spliced[24].truth, *spliced[25].truth) > 5.0);
  CHECK(spliced[25].timestamp > spliced[24].timestamp);
  CHECK_FALSE(WriteSplicedLog(kIntelLog, SpliceSpec{0, 25, 35, 99}, dir + "/bad.log").ok());
}

// Returns the errors of each update of a run.
std::vector<double> RunErrors(const LocalizeOptions& options) {
  std::vector<double> errors;
  auto summary = RunLocalize(options, [&](const LocalizeProgress& p) {
    if (p.stage == LocalizeProgress::Stage::kStep) errors.push_back(p.error_xy_m.value_or(1e9));
  });
  REQUIRE(summary.ok());
  return errors;
}

// Returns the first 1-based update from `from` on after which every error stays
// within `tolerance`, or 0.
int BackWithin(const std::vector<double>& errors, int from, double tolerance) {
  int back = 0;
  for (int i = static_cast<int>(errors.size()); i >= from; --i) {
    if (errors[i - 1] > tolerance) break;
    back = i;
  }
  return back;
}

TEST_CASE("Kidnapped robot: with --recovery the estimate returns after the splice") {
  const TempDir scratch("amloc_study_kidnap");
  const std::string dir = scratch.path();
  REQUIRE(WriteSplicedLog(kIntelLog, SpliceSpec{0, 25, 35, 60}, dir + "/kidnapped.log").ok());
  constexpr int kSplice = 26;  // the first update after the robot was carried away
  LocalizeOptions options = CoarseIntel(dir + "/kidnapped.log", 0.25, 36);
  options.recovery = 0.05;
  const std::vector<double> mixed = RunErrors(options);
  REQUIRE(mixed.size() == 50);
  INFO("errors with recovery: " << [&] {
    std::ostringstream s;
    for (double e : mixed) s << e << " ";
    return s.str();
  }());
  // Localized before the kidnapping, back within 10 updates after it (on this
  // log with 24 beams it is back at the first update after the splice).
  CHECK(mixed[kSplice - 2] < 0.5);
  const int back = BackWithin(mixed, kSplice, 0.5);
  CHECK(back > 0);
  CHECK(back <= kSplice + 10);

  options.recovery = 0;
  const std::vector<double> plain = RunErrors(options);
  REQUIRE(plain.size() == 50);
  CHECK(plain[kSplice - 2] < 0.5);
  CHECK(plain[kSplice - 1] > 0.5);  // lost: the belief is where the robot was
  // Without recovery the belief stays where the robot was (documented in
  // docs/evaluation.md): it comes back later or not at all.
  const int plain_back = BackWithin(plain, kSplice, 0.5);
  CHECK((plain_back == 0 || plain_back > back));
}

TEST_CASE("The active-sensing replay writes both policies' curves") {
  const TempDir scratch("amloc_study_active");
  const std::string dir = scratch.path();
  ActiveSensingStudyOptions study;
  study.base = CoarseIntel(kIntelLog, 0.4, 36);
  study.runs = 2;
  study.readings = 6;
  study.out_dir = dir;
  auto summary = RunActiveSensingStudy(study, nullptr);
  REQUIRE(summary.ok());
  const nlohmann::json& s = summary.value().summary;
  CHECK(summary.value().start_scans == std::vector<int>{0, 54});
  CHECK(s["start_scans"] == nlohmann::json({0, 54}));
  for (const char* policy : {"entropy", "random"}) {
    INFO(policy);
    REQUIRE(s[policy]["entropy_mean"].size() == 6);
    CHECK(s[policy]["runs"].size() == 2);
    // One beam per update: the entropy falls from that of the uniform prior.
    CHECK(s[policy]["entropy_mean"][5].get<double>() < s[policy]["entropy_mean"][0].get<double>());
    CHECK(s[policy]["error_xy_mean"][0].is_number());
  }
  CHECK(Exists(dir + "/entropy.png"));
  CHECK(Exists(dir + "/error_xy.png"));
  const std::string csv = test::ReadBytes(dir + "/active_sensing.csv");
  CHECK(std::count(csv.begin(), csv.end(), '\n') == 1 + 2 * 2 * 6);
  CHECK_FALSE(Exists(dir + "/.slice.log"));
}

}  // namespace
}  // namespace amloc
