#include "engine/app/kidnap_study.h"

#include <cmath>
#include <cstdio>
#include <set>

#include "engine/app/shard_recorder.h"
#include "engine/io/atomic_file.h"
#include "engine/io/directory.h"

namespace amloc {
namespace {

constexpr const char* kSplicedLogName = "kidnapped.log";

// Returns `value`, or nothing where it is not finite (an update without truth).
std::optional<double> Finite(double value) {
  return std::isfinite(value) ? std::optional<double>(value) : std::nullopt;
}

// Returns the first update (1-based) from `splice_step` on after which every
// error stays within `tolerance_m`, or nothing when the last is not within.
std::optional<int> BackWithin(const std::vector<double>& errors, int splice_step,
                              double tolerance_m) {
  std::optional<int> back;
  for (int i = static_cast<int>(errors.size()) - 1; i >= splice_step - 1; --i) {
    if (!(errors[i] <= tolerance_m)) break;
    back = i + 1;
  }
  return back;
}

// Returns `share` as the study names it: "0.05".
std::string ShareText(double share) {
  char text[32];
  std::snprintf(text, sizeof(text), "%g", share);
  return text;
}

// Returns the file stem of the run with `share`: "recovery_0.05".
std::string RecoveryStem(double share) { return "recovery_" + ShareText(share); }

// Returns an error naming the first share outside [0, 1] or given twice (two
// runs would write the same files), or ok.
Status CheckRecoveries(const std::vector<double>& recoveries) {
  if (recoveries.empty()) return MakeError("", 0, "recoveries", "no recovery share to study");
  std::set<std::string> stems;
  for (double share : recoveries) {
    if (!(share >= 0 && share <= 1)) {
      return MakeError("", 0, "recoveries", "not a share in [0, 1]: " + ShareText(share));
    }
    if (!stems.insert(RecoveryStem(share)).second) {
      return MakeError("", 0, "recoveries", ShareText(share) + " given twice");
    }
  }
  return Status();
}

}  // namespace

Result<KidnapStudyResult> RunKidnapStudy(const KidnapStudyOptions& options,
                                         const StudyProgressCallback& progress) {
  Status valid = CheckRecoveries(options.recoveries);
  if (!valid.ok()) return valid.error();
  Status made = EnsureDirectory(options.out_dir, "out_dir");
  if (!made.ok()) return made.error();
  const int runs = static_cast<int>(options.recoveries.size());
  Result<ShardRecorder> shard =
      ShardRecorder::Begin(options.shard, options.out_dir, options.base.world.map_path,
                           options.base.seed, runs, "{recoveries} shares");
  if (!shard.ok()) return shard.error();
  const std::string log = options.out_dir + "/" + kSplicedLogName;
  Status spliced = WriteSplicedLog(options.base.input.log_path, options.splice, log);
  if (!spliced.ok()) return spliced.error();
  shard.value().AddFile(kSplicedLogName);
  const SpliceSpec& splice = options.splice;
  const int splice_step = splice.first_end - splice.first_begin + 1;
  const int updates = splice_step - 1 + splice.second_end - splice.second_begin;
  const double tolerance_m = options.base.tolerance.xy_m;

  for (int run : shard.value().runs()) {
    const double recovery = options.recoveries[run - 1];
    const std::string stem = RecoveryStem(recovery);
    LocalizeOptions o = options.base;
    o.input.log_path = log;
    o.recovery = recovery;
    o.outputs = LocalizeOutputs();
    o.outputs.poses_csv = options.out_dir + "/" + stem + ".csv";
    std::vector<double> errors;
    Result<LocalizeSummary> summary = RunLocalize(o, [&](const LocalizeProgress& p) {
      if (p.stage == LocalizeProgress::Stage::kStep) {
        errors.push_back(p.error_xy_m.value_or(std::nan("")));
        if (progress) progress(StudyProgress{run, runs, stem, p.step, updates, ""});
      } else if (p.stage == LocalizeProgress::Stage::kWarning && progress) {
        progress(StudyProgress{run, runs, stem, p.step, updates, p.message});
      }
    });
    if (!summary.ok()) return summary.error();
    // The summary names the log as the study folder holds it, wherever that folder
    // is: a shard's summary is then the unsharded study's (timings apart).
    LocalizeSummary named = summary.value();
    named.log.file = kSplicedLogName;
    Status summarized = WriteTextFileAtomically(options.out_dir + "/" + stem + ".json",
                                                named.ToJson().dump(2) + "\n");
    if (!summarized.ok()) return summarized.error();
    KidnapRun record;
    record.run = run;
    record.recovery = recovery;
    if (splice_step >= 2 && static_cast<int>(errors.size()) >= splice_step - 1) {
      record.error_before_m = Finite(errors[splice_step - 2]);
    }
    record.back_step = BackWithin(errors, splice_step, tolerance_m);
    if (!errors.empty()) record.final_error_m = Finite(errors.back());
    record.total_s = summary.value().timing.total_s;
    record.per_update_ms = summary.value().timing.per_update_ms;
    record.representation = summary.value().representation.name;
    Status written = WriteKidnapRecord(options.out_dir, record);
    if (!written.ok()) return written.error();
    for (const char* extension : {".csv", ".json"}) shard.value().AddFile(stem + extension);
    shard.value().AddFile(RunRecordName(run));
  }

  const nlohmann::json settings = {{"map", options.base.world.map_path},
                                   {"log", options.base.input.log_path},
                                   {"first", {splice.first_begin, splice.first_end}},
                                   {"second", {splice.second_begin, splice.second_end}},
                                   {"splice_step", splice_step},
                                   {"recoveries", options.recoveries},
                                   {"tolerance_xy_m", tolerance_m}};
  if (shard.value().sharded()) {
    Status finished = shard.value().Finish(settings);
    if (!finished.ok()) return finished.error();
    KidnapStudyResult result;
    result.splice_step = splice_step;
    result.tolerance_xy_m = tolerance_m;
    return result;
  }
  return AssembleKidnapStudy(options.out_dir, runs, settings);
}

}  // namespace amloc
