// `--shard K/N` on the experiments and studies: parsing it with our own messages, the
// request (command and options) a shard records, and its progress lines.
#ifndef AMLOC_CLI_SHARD_OPTIONS_H_
#define AMLOC_CLI_SHARD_OPTIONS_H_

#include <CLI/CLI.hpp>
#include <optional>
#include <string>

#include "engine/app/shard.h"

namespace amloc::cli {

// The commands that take --shard, as their manifests name them.
inline constexpr const char* kSensingExperimentCommand = "experiment active-sensing";
inline constexpr const char* kNavigationExperimentCommand = "experiment active-navigation";
inline constexpr const char* kActiveSensingStudyCommand = "study active-sensing";
inline constexpr const char* kResolutionStudyCommand = "study resolutions";
inline constexpr const char* kKidnapStudyCommand = "study kidnap";

// Returns the shard in `text` ("K/N", 0 <= K < N), or an error message.
Result<ShardSpec> ParseShard(const std::string& text);

// Adds --shard K/N to `command`, storing the parsed shard in `shard`.
void AddShardOption(CLI::App& command, std::optional<ShardSpec>& shard);

// Adds --shard K/N to `command`, which cannot be sharded: it is refused with `why`.
void AddShardRefusal(CLI::App& command, const std::string& why);

// Returns the request of a sharded run of `command` (named `name`): the shard and
// every option's value but --out, --shard, --threads and --help; nullopt without
// `shard`.
std::optional<ShardRequest> ShardRequestOf(const CLI::App& command, const std::string& name,
                                           const std::optional<ShardSpec>& shard);

// Returns whether `out_dir` already holds `request`'s complete shard, and then
// says so on stderr: the caller has nothing to do.
bool SayIfShardComplete(const std::optional<ShardRequest>& request, const std::string& out_dir);

// Says on stdout that `request`'s shard is done in `out_dir` and how to merge it.
void SayShardDone(const ShardRequest& request, const std::string& out_dir);

// Returns the progress label of run `run` of `runs`: "run 5/12", or in a shard
// "shard 0/4: run 5/12 (2 of 3 in this shard)".
std::string RunLabel(const std::optional<ShardRequest>& request, int run, int runs);

}  // namespace amloc::cli

#endif  // AMLOC_CLI_SHARD_OPTIONS_H_
