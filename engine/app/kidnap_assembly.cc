#include "engine/app/kidnap_assembly.h"

#include "engine/app/json_file.h"
#include "engine/app/shard.h"
#include "engine/io/atomic_file.h"
#include "engine/io/json_optional.h"

namespace amloc {
namespace {

using Json = nlohmann::json;

// Reads the record of run `run` from `dir`.
Result<KidnapRun> ReadKidnapRecord(const std::string& dir, int run) {
  const std::string path = dir + "/" + RunRecordName(run);
  Result<Json> read = ReadJsonFile(path);
  if (!read.ok()) return read.error();
  const Json& j = read.value();
  KidnapRun r;
  for (const Status& s :
       {ReadField(j, "run", path, r.run), ReadField(j, "recovery", path, r.recovery),
        ReadOptionalField(j, "error_before_m", path, r.error_before_m),
        ReadOptionalField(j, "back_step", path, r.back_step),
        ReadOptionalField(j, "final_error_m", path, r.final_error_m),
        ReadField(j, "total_s", path, r.total_s),
        ReadField(j, "per_update_ms", path, r.per_update_ms),
        ReadField(j, "representation", path, r.representation)}) {
    if (!s.ok()) return s.error();
  }
  if (r.run != run) return MakeError(path, 0, "run", "is not " + std::to_string(run));
  return r;
}

}  // namespace

Status WriteKidnapRecord(const std::string& dir, const KidnapRun& run) {
  const Json j = {{"run", run.run},
                  {"recovery", run.recovery},
                  {"error_before_m", OrNull(run.error_before_m)},
                  {"back_step", OrNull(run.back_step)},
                  {"final_error_m", OrNull(run.final_error_m)},
                  {"total_s", run.total_s},
                  {"per_update_ms", run.per_update_ms},
                  {"representation", run.representation}};
  return WriteTextFileAtomically(dir + "/" + RunRecordName(run.run), j.dump(2) + "\n");
}

Result<KidnapStudyResult> AssembleKidnapStudy(const std::string& dir, int runs,
                                              const Json& settings) {
  KidnapStudyResult result;
  for (const Status& s :
       {ReadField(settings, "splice_step", "settings", result.splice_step),
        ReadField(settings, "tolerance_xy_m", "settings", result.tolerance_xy_m)}) {
    if (!s.ok()) return s.error();
  }
  for (int run = 1; run <= runs; ++run) {
    Result<KidnapRun> record = ReadKidnapRecord(dir, run);
    if (!record.ok()) return record.error();
    result.runs.push_back(std::move(record).value());
  }
  return result;
}

}  // namespace amloc
