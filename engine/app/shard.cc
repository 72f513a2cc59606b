#include "engine/app/shard.h"

#include <cstdio>
#include <filesystem>

#include "engine/app/json_file.h"
#include "engine/io/atomic_file.h"
#include "engine/io/directory.h"

#ifndef AMLOC_GIT_COMMIT
#define AMLOC_GIT_COMMIT "unknown"
#endif

namespace amloc {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::json;

constexpr const char* kFormat = "amloc shard";

// Returns "shard K/N in DIR".
std::string Where(const ShardManifest& m, const std::string& dir) {
  return "shard " + ShardName(m.shard) + " in " + dir;
}

// Returns the first key whose value differs between the objects `a` and `b`
// (a key only one has counts), or "" when they are equal.
std::string FirstDifference(const Json& a, const Json& b) {
  if (!a.is_object() || !b.is_object()) return a == b ? "" : "(value)";
  for (const auto& [key, value] : a.items()) {
    if (!b.contains(key) || b[key] != value) return key;
  }
  for (const auto& [key, value] : b.items()) {
    if (!a.contains(key)) return key;
  }
  return "";
}

// Returns an error naming the two shards and what differs between them, or ok.
Status CheckSameSweep(const ShardManifest& a, const std::string& dir_a, const ShardManifest& b,
                      const std::string& dir_b) {
  const auto differ = [&](const std::string& what, const std::string& va, const std::string& vb) {
    return MakeError(Where(b, dir_b) + " does not fit " + Where(a, dir_a) + ": " + what +
                     " differs (" + vb + " against " + va + ")");
  };
  if (a.command != b.command) return differ("the command", a.command, b.command);
  if (a.map != b.map) return differ("the map", a.map, b.map);
  if (a.seed != b.seed) return differ("the seed", std::to_string(a.seed), std::to_string(b.seed));
  if (a.commit != b.commit) return differ("the commit", a.commit, b.commit);
  if (a.shard.count != b.shard.count) {
    return differ("the shard count", std::to_string(a.shard.count), std::to_string(b.shard.count));
  }
  if (a.runs != b.runs) return differ("runs", std::to_string(a.runs), std::to_string(b.runs));
  const std::string option = FirstDifference(a.options, b.options);
  if (!option.empty()) {
    const auto value = [&](const Json& o) {
      return o.contains(option) ? o[option].dump() : std::string("unset");
    };
    return differ("option " + option, value(a.options), value(b.options));
  }
  const std::string setting = FirstDifference(a.settings, b.settings);
  if (!setting.empty()) {
    const auto value = [&](const Json& s) {
      return s.contains(setting) ? s[setting].dump() : std::string("unset");
    };
    return differ("setting " + setting, value(a.settings), value(b.settings));
  }
  return Status();
}

}  // namespace

std::vector<int> RunsOfShard(const ShardSpec& shard, int runs) {
  std::vector<int> mine;
  for (int run = shard.index + 1; run <= runs; run += shard.count) mine.push_back(run);
  return mine;
}

std::string RunRecordName(int run) {
  char name[32];
  std::snprintf(name, sizeof(name), "run_%02d.json", run);
  return name;
}

std::string ShardName(const ShardSpec& shard) {
  return std::to_string(shard.index) + "/" + std::to_string(shard.count);
}

Json ShardManifest::ToJson() const {
  return {{"format", kFormat},
          {"command", command},
          {"options", options},
          {"map", map},
          {"seed", seed},
          {"commit", commit},
          {"shard", {{"index", shard.index}, {"count", shard.count}}},
          {"runs", runs},
          {"run_indices", run_indices},
          {"settings", settings},
          {"files", files},
          {"done", done}};
}

std::string BuildCommit() { return AMLOC_GIT_COMMIT; }

ShardManifest StartManifest(const ShardRequest& request, const std::string& map, std::uint64_t seed,
                            int runs) {
  ShardManifest m;
  m.command = request.command;
  m.options = request.options;
  m.map = map;
  m.seed = seed;
  m.commit = BuildCommit();
  m.shard = request.spec;
  m.runs = runs;
  m.run_indices = RunsOfShard(request.spec, runs);
  return m;
}

Status WriteShardManifest(const std::string& dir, const ShardManifest& manifest) {
  return WriteTextFileAtomically(dir + "/" + kShardManifestName, manifest.ToJson().dump(2) + "\n");
}

Result<ShardManifest> ReadShardManifest(const std::string& dir) {
  const std::string path = dir + "/" + kShardManifestName;
  if (!fs::exists(path)) {
    return MakeError(dir, 0, "", "no shard.json: not the folder of a shard, or it never started");
  }
  Result<Json> read = ReadJsonFile(path);
  if (!read.ok()) return read.error();
  const Json& j = read.value();
  if (!j.contains("format") || j["format"] != kFormat) {
    return MakeError(path, 0, "format", std::string("expected \"") + kFormat + "\"");
  }
  ShardManifest m;
  Json shard;
  for (const Status& s :
       {ReadField(j, "command", path, m.command), ReadField(j, "options", path, m.options),
        ReadField(j, "map", path, m.map), ReadField(j, "seed", path, m.seed),
        ReadField(j, "commit", path, m.commit), ReadField(j, "shard", path, shard),
        ReadField(j, "runs", path, m.runs), ReadField(j, "run_indices", path, m.run_indices),
        ReadField(j, "settings", path, m.settings), ReadField(j, "files", path, m.files),
        ReadField(j, "done", path, m.done)}) {
    if (!s.ok()) return s.error();
  }
  for (const Status& s : {ReadField(shard, "index", path, m.shard.index),
                          ReadField(shard, "count", path, m.shard.count)}) {
    if (!s.ok()) return s.error();
  }
  if (m.shard.count < 1 || m.shard.index < 0 || m.shard.index >= m.shard.count) {
    return MakeError(path, 0, "shard", "needs 0 <= index < count");
  }
  if (m.run_indices != RunsOfShard(m.shard, m.runs)) {
    return MakeError(path, 0, "run_indices", "are not the runs of shard " + ShardName(m.shard));
  }
  return m;
}

bool ShardIsComplete(const std::string& dir, const ShardRequest& request) {
  Result<ShardManifest> read = ReadShardManifest(dir);
  if (!read.ok()) return false;
  const ShardManifest& m = read.value();
  if (!m.done || m.command != request.command || m.options != request.options ||
      m.commit != BuildCommit() || m.shard.index != request.spec.index ||
      m.shard.count != request.spec.count) {
    return false;
  }
  for (const std::string& file : m.files) {
    if (!fs::exists(dir + "/" + file)) return false;
  }
  return true;
}

Result<ShardSet> ReadShardSet(const std::vector<std::string>& dirs) {
  if (dirs.empty()) return MakeError("", 0, "shards", "no shard folders given");
  std::vector<ShardManifest> read;
  for (const std::string& dir : dirs) {
    Result<ShardManifest> m = ReadShardManifest(dir);
    if (!m.ok()) return m.error();
    if (!m.value().done) {
      return MakeError(Where(m.value(), dir) + " is not done: rerun it (--shard " +
                       ShardName(m.value().shard) + ")");
    }
    read.push_back(std::move(m).value());
  }
  for (std::size_t i = 1; i < read.size(); ++i) {
    Status same = CheckSameSweep(read[0], dirs[0], read[i], dirs[i]);
    if (!same.ok()) return same.error();
  }
  const int count = read[0].shard.count;
  ShardSet set;
  set.shards.resize(count);
  set.dirs.resize(count);
  for (std::size_t i = 0; i < read.size(); ++i) {
    const int k = read[i].shard.index;
    if (!set.dirs[k].empty()) {
      return MakeError("shard " + ShardName(read[i].shard) + " given twice: " + set.dirs[k] +
                       " and " + dirs[i]);
    }
    set.dirs[k] = dirs[i];
    set.shards[k] = read[i];
  }
  std::string missing;
  for (int k = 0; k < count; ++k) {
    if (set.dirs[k].empty()) missing += (missing.empty() ? "" : ", ") + ShardName({k, count});
  }
  if (!missing.empty()) {
    return MakeError("missing shard(s) " + missing + " of " + read[0].command +
                     "; run them (--shard K/N) and merge again");
  }
  return set;
}

Status CopyShardFiles(const ShardSet& set, const std::string& out_dir) {
  Status made = EnsureDirectory(out_dir, "out_dir");
  if (!made.ok()) return made;
  for (std::size_t k = 0; k < set.shards.size(); ++k) {
    for (const std::string& file : set.shards[k].files) {
      const fs::path from = fs::path(set.dirs[k]) / file;
      const fs::path to = fs::path(out_dir) / file;
      std::error_code error;
      if (fs::exists(to) && fs::equivalent(from, to, error)) continue;  // merging in place
      fs::copy(from, to, fs::copy_options::recursive | fs::copy_options::overwrite_existing, error);
      if (error) {
        return WithCode(MakeError(from.string(), 0, "",
                                  "cannot copy to " + to.string() + ": " + error.message()),
                        ErrorCode::kIo);
      }
    }
  }
  return Status();
}

}  // namespace amloc
