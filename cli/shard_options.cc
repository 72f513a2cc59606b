#include "cli/shard_options.h"

#include <cstdio>
#include <set>

namespace amloc::cli {

Result<ShardSpec> ParseShard(const std::string& text) {
  ShardSpec shard;
  char rest = 0;
  if (std::sscanf(text.c_str(), "%d/%d%c", &shard.index, &shard.count, &rest) != 2) {
    return MakeError("", 0, "shard", "expected K/N (shard K of N, 0 <= K < N), got '" + text + "'");
  }
  if (shard.count < 1) {
    return MakeError("", 0, "shard", "N must be >= 1, got '" + text + "'");
  }
  if (shard.index < 0 || shard.index >= shard.count) {
    return MakeError("", 0, "shard",
                     "K must be in 0.." + std::to_string(shard.count - 1) + " (Slurm: --array=0-" +
                         std::to_string(shard.count - 1) + "), got '" + text + "'");
  }
  return shard;
}

void AddShardOption(CLI::App& command, std::optional<ShardSpec>& shard) {
  command
      .add_option_function<std::string>(
          "--shard", [&shard](const std::string& text) { shard = ParseShard(text).value(); },
          "Run shard K of N only (runs r with (r-1) mod N = K; K from 0, as Slurm's "
          "$SLURM_ARRAY_TASK_ID); `amloc merge` assembles the shards")
      ->type_name("K/N")
      ->check(CLI::Validator(
          [](std::string& text) -> std::string {
            Result<ShardSpec> parsed = ParseShard(text);
            return parsed.ok() ? "" : parsed.error().message;
          },
          ""));
}

void AddShardRefusal(CLI::App& command, const std::string& why) {
  command.add_option("--shard")
      ->description("Not offered: " + why)
      ->type_name("K/N")
      ->check(CLI::Validator(
          [why](std::string&) -> std::string { return "cannot be sharded: " + why; }, ""));
}

std::optional<ShardRequest> ShardRequestOf(const CLI::App& command, const std::string& name,
                                           const std::optional<ShardSpec>& shard) {
  if (!shard) return std::nullopt;
  static const std::set<std::string> kNotIdentity = {"--out", "--shard", "--threads", "--help"};
  ShardRequest request;
  request.spec = *shard;
  request.command = name;
  request.options = nlohmann::json::object();
  for (const CLI::Option* option : command.get_options()) {
    if (option->get_lnames().empty()) continue;
    const std::string flag = "--" + option->get_lnames().front();
    if (kNotIdentity.count(flag)) continue;
    std::string value;
    if (option->count() > 0) {
      for (const std::string& result : option->results()) {
        value += (value.empty() ? "" : ",") + result;
      }
    } else {
      value = option->get_default_str();
    }
    request.options[flag] = value;
  }
  return request;
}

bool SayIfShardComplete(const std::optional<ShardRequest>& request, const std::string& out_dir) {
  if (!request || !ShardIsComplete(out_dir, *request)) return false;
  std::fprintf(stderr, "amloc: shard %s in %s is complete: nothing to do\n",
               ShardName(request->spec).c_str(), out_dir.c_str());
  return true;
}

void SayShardDone(const ShardRequest& request, const std::string& out_dir) {
  std::printf(
      "shard %s done: wrote %s/shard.json and a record per run; merge the shards with "
      "`amloc merge --out DIR SHARD_DIR...`\n",
      ShardName(request.spec).c_str(), out_dir.c_str());
}

std::string RunLabel(const std::optional<ShardRequest>& request, int run, int runs) {
  std::string label = "run " + std::to_string(run) + "/" + std::to_string(runs);
  if (!request) return label;
  const std::vector<int> mine = RunsOfShard(request->spec, runs);
  const int position = (run - 1) / request->spec.count + 1;
  return "shard " + ShardName(request->spec) + ": " + label + " (" + std::to_string(position) +
         " of " + std::to_string(mine.size()) + " in this shard)";
}

}  // namespace amloc::cli
