// Sharded studies: shards of the resolution study, split in 2 and in 3, merge
// into the unsharded study but for what each grid measured of its machine (times
// and peak RSS, kept per grid); a missing shard is refused by name; the kidnap
// study refuses a recovery share it cannot run.
#include <catch2/catch.hpp>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "engine/app/kidnap_study.h"
#include "engine/app/resolution_assembly.h"
#include "engine/app/resolution_study.h"
#include "tests/support/files.h"
#include "tests/support/intel.h"
#include "tests/support/temp_dir.h"

namespace amloc {
namespace {

using Json = nlohmann::json;
using test::TempDir;

// What a grid measures of the machine it ran on, as summary.json, the records
// and resolutions.csv name it: these differ between any two runs.
const std::set<std::string> kMeasured = {"peak_rss_mb",
                                         "per_update_ms",
                                         "first_updates_ms",
                                         "model_s",
                                         "total_s",
                                         "per_update_ms_vs_cells_slope",
                                         "first_updates_ms_vs_cells_slope",
                                         "peak_rss_mb_vs_cells_slope"};

// Returns `j` with every measured field removed, at any depth.
Json Unmeasured(Json j) {
  if (j.is_object()) {
    for (const std::string& key : kMeasured) j.erase(key);
    for (auto& [key, value] : j.items()) value = Unmeasured(value);
  } else if (j.is_array()) {
    for (Json& value : j) value = Unmeasured(value);
  }
  return j;
}

// Returns the CSV at `path` with the cells of its measured columns emptied.
std::string UnmeasuredCsv(const std::string& path) {
  std::istringstream in(test::ReadBytes(path));
  std::string header;
  std::getline(in, header);
  std::vector<bool> measured;
  std::istringstream names(header);
  for (std::string name; std::getline(names, name, ',');) {
    measured.push_back(kMeasured.count(name) > 0);
  }
  std::string out = header + "\n";
  for (std::string line; std::getline(in, line);) {
    std::istringstream cells(line);
    std::string cell;
    for (std::size_t column = 0; std::getline(cells, cell, ','); ++column) {
      const bool blank = column < measured.size() && measured[column];
      out += (column ? "," : "") + (blank ? std::string() : cell);
    }
    out += "\n";
  }
  return out;
}

// Four grids of the Intel log's first 8 updates, smallest first: 0.5 m x 12,
// 0.5 m x 36, 0.25 m x 12 and 0.25 m x 36, which 4 MiB refuses.
ResolutionStudyOptions TinyResolutions(const std::string& out_dir) {
  ResolutionStudyOptions study;
  study.base = test::IntelLaserOptions(test::IntelLogPath(), 0.4, 36);
  study.base.world.backend.kind = BackendKind::kCpu;
  study.base.input.max_steps = 8;
  study.base.world.memory_limit_bytes = 4ull << 20;
  study.xy_res = {0.25, 0.5};
  study.angles = {36, 12};
  study.out_dir = out_dir;
  return study;
}

// Runs shard `index` of `count` of the tiny study into `dir`.
void RunResolutionShard(const std::string& dir, int index, int count) {
  ResolutionStudyOptions study = TinyResolutions(dir);
  study.shard = ShardRequest{{index, count}, "study resolutions", {{"--xy-res", "0.25,0.5"}}};
  Result<ResolutionStudyResult> result = RunResolutionStudy(study, {});
  REQUIRE(result.ok());
  CHECK(result.value().rows.empty());
}

TEST_CASE(
    "merged shards of the resolution study are the unsharded one but for what grids measured") {
  TempDir tmp("amloc_study_shard");
  const std::string full = tmp.File("full");
  Result<ResolutionStudyResult> unsharded = RunResolutionStudy(TinyResolutions(full), {});
  REQUIRE(unsharded.ok());
  REQUIRE(unsharded.value().rows.size() == 4);
  REQUIRE(unsharded.value().rows.back().refused);
  for (int count : {2, 3}) {
    INFO(count << " shards");
    const std::string merged = tmp.File("merged" + std::to_string(count));
    std::vector<std::string> dirs;
    for (int k = count - 1; k >= 0; --k) {  // any order
      dirs.push_back(tmp.File("s" + std::to_string(count) + "_" + std::to_string(k)));
      RunResolutionShard(dirs.back(), k, count);
    }
    Result<ShardSet> set = ReadShardSet(dirs);
    REQUIRE(set.ok());
    REQUIRE(CopyShardFiles(set.value(), merged).ok());
    const ShardManifest& first = set.value().shards[0];
    CHECK(first.runs == 4);
    Result<ResolutionStudyResult> assembled =
        AssembleResolutionStudy(merged, first.runs, first.settings, FigureFormat::kPng, {});
    REQUIRE(assembled.ok());
    CHECK(Unmeasured(assembled.value().summary) == Unmeasured(unsharded.value().summary));
    CHECK(UnmeasuredCsv(merged + "/resolutions.csv") == UnmeasuredCsv(full + "/resolutions.csv"));
    for (const char* name : {"accuracy_vs_resolution.png", "first_fix_vs_resolution.png"}) {
      INFO(name);
      CHECK(test::ReadBytes(merged + "/" + name) == test::ReadBytes(full + "/" + name));
    }
    // Each grid keeps the times its own shard measured.
    for (int grid = 1; grid <= 4; ++grid) {
      const int shard = (grid - 1) % count;
      const Json record =
          test::ReadJson(set.value().dirs[shard] + "/" + RunRecordName(grid))["row"];
      INFO("grid " << grid);
      CHECK(assembled.value().summary["grids"][grid - 1]["per_update_ms"] ==
            record["per_update_ms"]);
      CHECK(Unmeasured(record) == Unmeasured(unsharded.value().summary["grids"][grid - 1]));
    }
  }
}

TEST_CASE("merge refuses a resolution study with a shard missing, naming it") {
  TempDir tmp("amloc_study_shard");
  const std::string a = tmp.File("a"), c = tmp.File("c");
  RunResolutionShard(a, 0, 3);
  RunResolutionShard(c, 2, 3);
  Result<ShardSet> set = ReadShardSet({a, c});
  REQUIRE_FALSE(set.ok());
  CHECK_THAT(set.error().message, Catch::Contains("missing shard(s) 1/3 of study resolutions"));
}

TEST_CASE("a resolution study refuses more shards than grids") {
  TempDir tmp("amloc_study_shard");
  ResolutionStudyOptions study = TinyResolutions(tmp.path());
  study.shard = ShardRequest{{0, 5}, "study resolutions", Json::object()};
  Result<ResolutionStudyResult> result = RunResolutionStudy(study, {});
  REQUIRE_FALSE(result.ok());
  CHECK(result.error().field == "shard");
  CHECK_THAT(result.error().Message(), Catch::Contains("more shards (5) than grids"));
}

TEST_CASE("the kidnap study refuses a share outside [0, 1] or given twice") {
  TempDir tmp("amloc_study_shard");
  KidnapStudyOptions study;
  study.base = test::IntelLaserOptions(test::IntelLogPath(), 0.4, 36);
  study.splice = SpliceSpec{0, 10, 35, 45};
  study.out_dir = tmp.path();
  for (const auto& [shares, message] :
       {std::pair<std::vector<double>, std::string>{{0, 1.5}, "not a share in [0, 1]: 1.5"},
        {{0.05, 0, 0.05}, "0.05 given twice"},
        {{}, "no recovery share"}}) {
    study.recoveries = shares;
    Result<KidnapStudyResult> result = RunKidnapStudy(study, {});
    REQUIRE_FALSE(result.ok());
    CHECK(result.error().field == "recoveries");
    CHECK_THAT(result.error().message, Catch::Contains(message));
  }
}

}  // namespace
}  // namespace amloc
