// What a sweep (an experiment or a study) does about sharding as its runs go:
// unsharded nothing; sharded, it refuses more shards than runs, writes the
// manifest (not done) before the first run, lists each finished run's files and
// writes the manifest done at the end. Every sharded sweep goes through it.
#ifndef AMLOC_ENGINE_APP_SHARD_RECORDER_H_
#define AMLOC_ENGINE_APP_SHARD_RECORDER_H_

#include <cstdint>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "engine/app/shard.h"
#include "engine/common/status.h"

namespace amloc {

class ShardRecorder {
 public:
  // Starts a sweep of `runs` runs (named `units` in errors: "runs", "grids") into
  // `dir`, which exists: all of them unsharded (`request` nullopt); else the runs
  // of `request`'s shard, with its manifest for `map` and `seed` written not done.
  // An error: more shards than runs (field "shard"), or the manifest unwritten.
  static Result<ShardRecorder> Begin(const std::optional<ShardRequest>& request,
                                     const std::string& dir, const std::string& map,
                                     std::uint64_t seed, int runs, const std::string& units);

  // Returns the runs (1-based, ascending) this process runs.
  const std::vector<int>& runs() const { return runs_; }
  // Returns whether the sweep is a shard (merge assembles its outputs) or whole.
  bool sharded() const { return manifest_.has_value(); }

  // Lists `file` (relative to the folder) among the shard's outputs; nothing unsharded.
  void AddFile(const std::string& file);

  // Writes the manifest done, with the summary's `settings` (the same in every
  // shard) and the files listed; nothing unsharded.
  Status Finish(const nlohmann::json& settings);

 private:
  std::string dir_;
  std::vector<int> runs_;
  std::optional<ShardManifest> manifest_;
};

}  // namespace amloc

#endif  // AMLOC_ENGINE_APP_SHARD_RECORDER_H_
