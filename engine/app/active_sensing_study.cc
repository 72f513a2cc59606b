#include "engine/app/active_sensing_study.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "engine/app/shard_recorder.h"
#include "engine/io/directory.h"
#include "engine/io/json_optional.h"
#include "engine/log/log_surgery.h"
#include "engine/log/scan_reader.h"

namespace amloc {
Result<ActiveSensingStudyResult> RunActiveSensingStudy(const ActiveSensingStudyOptions& options,
                                                       const StudyProgressCallback& progress) {
  Status dir = EnsureDirectory(options.out_dir, "out_dir");
  if (!dir.ok()) return dir.error();
  if (options.readings <= 0) return MakeError("", 0, "readings", "must be positive");
  const LogInput& input = options.base.input;
  Result<int> scans = CountLogScans(input.log_path, input.log_format, options.base.world.sensor);
  if (!scans.ok()) return scans.error();
  std::vector<int> starts = options.start_scans;
  if (starts.empty()) {
    const int runs = std::max(1, options.runs);
    const int room = std::max(0, scans.value() - options.readings);
    for (int r = 0; r < runs; ++r) starts.push_back(runs == 1 ? 0 : room * r / (runs - 1));
  }
  for (int start : starts) {
    if (start < 0 || start >= scans.value()) {
      return MakeError(input.log_path, 0, "start_scans",
                       "start scan " + std::to_string(start) + " outside the log's " +
                           std::to_string(scans.value()) + " scans");
    }
  }
  const int runs = static_cast<int>(starts.size());
  const int length = options.readings;
  nlohmann::json settings = {
      {"map", options.base.world.map_path},
      {"log", input.log_path},
      {"readings", length},
      {"start_scans", starts},
      {"grid", {{"xy_res_m", options.base.world.xy_res}, {"angles", options.base.world.angles}}},
      {"tolerance",
       {{"xy_m", options.base.tolerance.xy_m}, {"theta_deg", options.base.tolerance.theta_deg}}}};
  Result<ShardRecorder> shard =
      ShardRecorder::Begin(options.shard, options.out_dir, options.base.world.map_path,
                           options.base.seed, runs, "start scans");
  if (!shard.ok()) return shard.error();
  const SensingPolicy policies[] = {SensingPolicy::kEntropy, SensingPolicy::kRandom};
  const std::string slice_path = options.out_dir + "/.slice.log";
  for (int run_number : shard.value().runs()) {
    const int r = run_number - 1;
    Status sliced =
        WriteLogSlice(input.log_path, options.base.world.sensor, starts[r], length, slice_path);
    if (!sliced.ok()) return sliced.error();
    ReplayRecord record;
    record.run = run_number;
    record.start_scan = starts[r];
    for (std::size_t p = 0; p < kReplayPolicies.size(); ++p) {
      const std::string name = kReplayPolicies[p];
      LocalizeOptions run = options.base;
      run.input.log_path = slice_path;
      run.sensing = policies[p];
      run.seed = options.base.seed + r;
      run.input.max_steps = length;
      run.outputs = LocalizeOutputs();
      std::vector<double> entropy(length, std::nan("")), error(length, std::nan(""));
      const std::string label = name + " from scan " + std::to_string(starts[r]);
      const int run_index = static_cast<int>(r * kReplayPolicies.size() + p) + 1;
      const int total_runs = static_cast<int>(runs * kReplayPolicies.size());
      const ProgressCallback on_step = [&](const LocalizeProgress& e) {
        if (e.stage == LocalizeProgress::Stage::kStep && e.step >= 1 && e.step <= length) {
          entropy[e.step - 1] = e.entropy;
          if (e.error_xy_m) error[e.step - 1] = *e.error_xy_m;
          if (progress) progress(StudyProgress{run_index, total_runs, label, e.step, length, ""});
        } else if (e.stage == LocalizeProgress::Stage::kWarning && progress) {
          progress(StudyProgress{run_index, total_runs, label, e.step, length, e.message});
        }
      };
      Result<LocalizeSummary> result = RunLocalize(run, on_step);
      if (!result.ok()) {
        std::remove(slice_path.c_str());
        return result.error();
      }
      const LocalizeSummary& s = result.value();
      record.policies[p] =
          ReplayCurves{entropy, error,
                       nlohmann::json{{"start_scan", starts[r]},
                                      {"steps", s.steps},
                                      {"first_within_step", OrNull(s.metrics.first_within_step)},
                                      {"converged_step", OrNull(s.metrics.converged_step)},
                                      {"final_entropy", s.final_entropy},
                                      {"error_final", s.ErrorFinalJson()}}};
    }
    Status written = WriteReplayRecord(options.out_dir, record);
    if (!written.ok()) return written.error();
    shard.value().AddFile(RunRecordName(run_number));
  }
  std::remove(slice_path.c_str());
  if (shard.value().sharded()) {
    Status finished = shard.value().Finish(settings);
    if (!finished.ok()) return finished.error();
    ActiveSensingStudyResult result;
    result.start_scans = starts;
    result.readings = length;
    result.summary = settings;
    return result;
  }
  return AssembleActiveSensingStudy(options.out_dir, runs, settings, options.figure_format,
                                    [&](const std::string& m) {
                                      if (progress)
                                        progress(StudyProgress{runs, runs, "", length, length, m});
                                    });
}

}  // namespace amloc
