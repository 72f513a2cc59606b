// Sharded experiments: shard K of N runs the runs r (1-based) with (r − 1) mod N
// = K, writes their per-run files into its own folder with a manifest
// (`shard.json`), and `merge` assembles a complete set of shards into the outputs
// one unsharded run writes. Every run's randomness derives from the seed and the
// run number only, so a run gives the same result in whichever shard it runs.
#ifndef AMLOC_ENGINE_APP_SHARD_H_
#define AMLOC_ENGINE_APP_SHARD_H_

#include <cstdint>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "engine/common/status.h"

namespace amloc {

// Shard `index` (0-based, as Slurm's array task ids from 0) of `count`.
struct ShardSpec {
  int index = 0;
  int count = 1;
};

// Returns the runs (1-based, ascending) of `shard` among runs 1..`runs`: those r
// with (r − 1) mod count = index.
std::vector<int> RunsOfShard(const ShardSpec& shard, int runs);
// Returns the file name of run `run`'s record (its exact results): "run_01.json".
std::string RunRecordName(int run);
// Returns "K/N".
std::string ShardName(const ShardSpec& shard);

// What the caller asks of a sharded run: which shard, and what identifies the
// sweep it belongs to (shards of one sweep carry the same command and options).
struct ShardRequest {
  ShardSpec spec;
  std::string command;     // the experiment, e.g. "experiment active-sensing"
  nlohmann::json options;  // every setting but the output folder and the shard
};

// The manifest a shard writes into its folder: first with done = false, then,
// once every per-run file is written, with done = true and the files listed.
struct ShardManifest {
  std::string command;
  nlohmann::json options;
  std::string map;
  std::uint64_t seed = 0;
  std::string commit;  // of the build that ran the shard; "unknown" outside git
  ShardSpec shard;
  int runs = 0;                    // runs in the whole sweep
  std::vector<int> run_indices;    // this shard's runs (1-based)
  nlohmann::json settings;         // the summary's settings, the same in every shard
  std::vector<std::string> files;  // per-run files and folders, relative to the shard folder
  bool done = false;

  // Returns the manifest as written to shard.json.
  nlohmann::json ToJson() const;
};

// The manifest's file name inside a shard folder.
inline constexpr const char* kShardManifestName = "shard.json";

// Returns the source commit the program was built from, or "unknown".
std::string BuildCommit();

// Returns a manifest for `request` over `runs` runs, not done, listing the shard's runs.
ShardManifest StartManifest(const ShardRequest& request, const std::string& map, std::uint64_t seed,
                            int runs);
// Writes `manifest` to `dir`/shard.json atomically.
Status WriteShardManifest(const std::string& dir, const ShardManifest& manifest);
// Reads `dir`/shard.json; an error names the file and the field at fault.
Result<ShardManifest> ReadShardManifest(const std::string& dir);

// Returns whether `dir` holds a done shard of `request` (same command, options,
// commit and shard) whose listed files all exist: rerunning it would change nothing.
bool ShardIsComplete(const std::string& dir, const ShardRequest& request);

// A complete set of shards of one sweep, by shard index.
struct ShardSet {
  std::vector<ShardManifest> shards;  // shards[k] is shard k
  std::vector<std::string> dirs;      // dirs[k] holds shard k
};

// Reads the shards in `dirs` and checks that they fit together: each is done,
// all have the same command, options, map, seed, commit, settings and count, and
// every shard is there exactly once. An error names the folders and the field
// that differ, the duplicated shard, or the missing shards.
Result<ShardSet> ReadShardSet(const std::vector<std::string>& dirs);

// Copies every shard's per-run files into `out_dir` (made when missing).
Status CopyShardFiles(const ShardSet& set, const std::string& out_dir);

}  // namespace amloc

#endif  // AMLOC_ENGINE_APP_SHARD_H_
