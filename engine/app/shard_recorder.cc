#include "engine/app/shard_recorder.h"

namespace amloc {

Result<ShardRecorder> ShardRecorder::Begin(const std::optional<ShardRequest>& request,
                                           const std::string& dir, const std::string& map,
                                           std::uint64_t seed, int runs, const std::string& units) {
  ShardRecorder recorder;
  recorder.dir_ = dir;
  if (!request) {
    recorder.runs_ = RunsOfShard(ShardSpec{}, runs);
    return recorder;
  }
  if (request->spec.count > runs) {
    return MakeError("", 0, "shard",
                     "more shards (" + std::to_string(request->spec.count) + ") than " + units +
                         " (" + std::to_string(runs) + ")");
  }
  recorder.manifest_ = StartManifest(*request, map, seed, runs);
  recorder.runs_ = recorder.manifest_->run_indices;
  Status started = WriteShardManifest(dir, *recorder.manifest_);
  if (!started.ok()) return started.error();
  return recorder;
}

void ShardRecorder::AddFile(const std::string& file) {
  if (manifest_) manifest_->files.push_back(file);
}

Status ShardRecorder::Finish(const nlohmann::json& settings) {
  if (!manifest_) return Status();
  manifest_->settings = settings;
  manifest_->done = true;
  return WriteShardManifest(dir_, *manifest_);
}

}  // namespace amloc
