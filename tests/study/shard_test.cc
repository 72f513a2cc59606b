// Sharded experiments: shards partition the runs, merged shards give the
// unsharded run's outputs byte for byte, shards that do not fit are refused by
// name, and a complete shard is recognised as such.
#include "engine/app/shard.h"

#include <catch2/catch.hpp>
#include <filesystem>
#include <set>
#include <string>
#include <vector>

#include "engine/app/navigation_experiment.h"
#include "engine/app/sensing_experiment.h"
#include "tests/support/files.h"
#include "tests/support/temp_dir.h"

namespace amloc {
namespace {

namespace fs = std::filesystem;
using test::TempDir;

// A tiny sensing experiment on the corridor map: 5 runs of 6 readings, coarse grid.
SensingExperimentOptions TinySensing(const std::string& out_dir) {
  SensingExperimentOptions o;
  o.world.map_path = std::string(AMLOC_MAPS_DIR) + "/corridor.yaml";
  o.world.xy_res = 0.4;
  o.world.angles = 36;
  o.runs = 5;
  o.steps = 6;
  o.seed = 3;
  o.out_dir = out_dir;
  return o;
}

// Returns a request for shard `index` of `count` with `seed` among its options.
ShardRequest Request(int index, int count, std::uint64_t seed = 3) {
  return ShardRequest{{index, count}, "experiment active-sensing", {{"--seed", seed}}};
}

// Runs shard `index` of `count` of the tiny experiment into `dir`.
void RunShard(const std::string& dir, int index, int count, std::uint64_t seed = 3) {
  SensingExperimentOptions o = TinySensing(dir);
  o.seed = seed;
  o.shard = Request(index, count, seed);
  Result<SensingExperimentResult> r = RunSensingExperiment(o, nullptr);
  REQUIRE(r.ok());
  CHECK(r.value().policies.empty());
}

// Returns the names of the plain files in `dir`.
std::set<std::string> FilesIn(const std::string& dir) {
  std::set<std::string> names;
  for (const auto& entry : fs::directory_iterator(dir)) names.insert(entry.path().filename());
  return names;
}

TEST_CASE("every run belongs to exactly one shard") {
  for (int count : {1, 2, 3, 7}) {
    std::vector<int> seen(20, 0);
    for (int k = 0; k < count; ++k) {
      for (int run : RunsOfShard({k, count}, 20)) {
        CHECK((run - 1) % count == k);
        ++seen[run - 1];
      }
    }
    for (int n : seen) CHECK(n == 1);
  }
  CHECK(RunsOfShard({1, 3}, 8) == std::vector<int>{2, 5, 8});
  CHECK(ShardName({1, 3}) == "1/3");
}

TEST_CASE("merged shards are byte for byte the unsharded sensing experiment") {
  TempDir tmp("amloc_shard");
  const std::string full = tmp.File("full"), merged = tmp.File("merged");
  Result<SensingExperimentResult> unsharded = RunSensingExperiment(TinySensing(full), nullptr);
  REQUIRE(unsharded.ok());
  std::vector<std::string> dirs;
  for (int k : {2, 0, 1}) {  // any order
    dirs.push_back(tmp.File("shard" + std::to_string(k)));
    RunShard(dirs.back(), k, 3);
  }
  CHECK(test::ReadJson(dirs[0] + "/shard.json")["run_indices"] == nlohmann::json{3});
  Result<ShardSet> set = ReadShardSet(dirs);
  REQUIRE(set.ok());
  REQUIRE(CopyShardFiles(set.value(), merged).ok());
  Result<SensingExperimentResult> assembled = AssembleSensingExperiment(
      merged, set.value().shards[0].runs, set.value().shards[0].settings, FigureFormat::kPng);
  REQUIRE(assembled.ok());
  CHECK(assembled.value().summary == unsharded.value().summary);
  const std::set<std::string> files = FilesIn(full);
  CHECK(files == FilesIn(merged));
  for (const char* name : {"entropy.csv", "random.csv", "summary.json", "entropy.png",
                           "error_xy.png", "error_theta.png", "run_05.json"}) {
    INFO(name);
    REQUIRE(files.count(name));
    CHECK(test::ReadBytes(full + "/" + name) == test::ReadBytes(merged + "/" + name));
  }
}

TEST_CASE("merge refuses shards that do not fit, naming them") {
  TempDir tmp("amloc_shard");
  const std::string a = tmp.File("a"), b = tmp.File("b"), c = tmp.File("c");
  RunShard(a, 0, 2);
  RunShard(b, 1, 2);
  RunShard(c, 1, 2, /*seed=*/4);
  REQUIRE(ReadShardSet({a, b}).ok());
  SECTION("a missing shard") {
    Result<ShardSet> set = ReadShardSet({a});
    REQUIRE(!set.ok());
    CHECK_THAT(set.error().message, Catch::Contains("missing shard(s) 1/2"));
  }
  SECTION("a shard given twice") {
    Result<ShardSet> set = ReadShardSet({a, b, b});
    REQUIRE(!set.ok());
    CHECK_THAT(set.error().message, Catch::Contains("shard 1/2 given twice: " + b + " and " + b));
  }
  SECTION("another seed") {
    Result<ShardSet> set = ReadShardSet({a, c});
    REQUIRE(!set.ok());
    CHECK_THAT(set.error().message,
               Catch::Contains("shard 1/2 in " + c + " does not fit shard 0/2 in " + a) &&
                   Catch::Contains("the seed differs (4 against 3)"));
  }
  SECTION("another count") {
    const std::string d = tmp.File("d");
    RunShard(d, 1, 3);
    Result<ShardSet> set = ReadShardSet({a, d});
    REQUIRE(!set.ok());
    CHECK_THAT(set.error().message, Catch::Contains("the shard count differs (3 against 2)"));
  }
  SECTION("a shard that is not done") {
    test::WriteJsonWithField(b + "/shard.json", test::ReadJson(b + "/shard.json"), "done", false);
    Result<ShardSet> set = ReadShardSet({a, b});
    REQUIRE(!set.ok());
    CHECK_THAT(set.error().message, Catch::Contains("shard 1/2 in " + b + " is not done"));
  }
  SECTION("a folder without a shard") {
    Result<ShardSet> set = ReadShardSet({a, tmp.path()});
    REQUIRE(!set.ok());
    CHECK_THAT(set.error().ToString(), Catch::Contains("no shard.json"));
  }
}

TEST_CASE("a shard with its outputs complete is recognised, another is not") {
  TempDir tmp("amloc_shard");
  const std::string dir = tmp.File("s");
  CHECK_FALSE(ShardIsComplete(dir, Request(0, 2)));
  RunShard(dir, 0, 2);
  CHECK(ShardIsComplete(dir, Request(0, 2)));
  CHECK_FALSE(ShardIsComplete(dir, Request(1, 2)));
  CHECK_FALSE(ShardIsComplete(dir, Request(0, 2, /*seed=*/5)));
  fs::remove(dir + "/run_03.json");
  CHECK_FALSE(ShardIsComplete(dir, Request(0, 2)));
}

TEST_CASE("more shards than runs are refused") {
  TempDir tmp("amloc_shard");
  SensingExperimentOptions o = TinySensing(tmp.File("s"));
  o.shard = Request(0, 6);
  Result<SensingExperimentResult> r = RunSensingExperiment(o, nullptr);
  REQUIRE(!r.ok());
  CHECK(r.error().field == "shard");
}

}  // namespace
}  // namespace amloc
