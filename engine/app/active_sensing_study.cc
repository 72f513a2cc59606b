#include "engine/app/active_sensing_study.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <utility>

#include "engine/eval/statistics.h"
#include "engine/io/atomic_file.h"
#include "engine/io/directory.h"
#include "engine/io/json_optional.h"
#include "engine/io/plot.h"
#include "engine/log/log_surgery.h"
#include "engine/log/scan_reader.h"

namespace amloc {
namespace {

// Returns `v` formatted for a CSV cell, or an empty cell when it is not finite.
std::string CsvCell(double v, const char* format) {
  if (!std::isfinite(v)) return "";
  char text[48];
  std::snprintf(text, sizeof(text), format, v);
  return text;
}

// Returns the curve as a JSON array with null where it is not finite.
nlohmann::json CurveJson(const std::vector<double>& values) {
  nlohmann::json out = nlohmann::json::array();
  for (double v : values)
    out.push_back(std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr));
  return out;
}

}  // namespace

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
  const std::vector<std::pair<std::string, SensingPolicy>> policies{
      {"entropy", SensingPolicy::kEntropy}, {"random", SensingPolicy::kRandom}};
  const int length = options.readings;
  std::string csv = "policy,run,start_scan,reading,entropy,error_xy_m,sensor_readings_used\n";
  ActiveSensingStudyResult result;
  result.start_scans = starts;
  result.readings = length;
  nlohmann::json& summary = result.summary;
  summary["map"] = options.base.world.map_path;
  summary["log"] = input.log_path;
  summary["readings"] = length;
  summary["start_scans"] = starts;
  summary["grid"] = {{"xy_res_m", options.base.world.xy_res},
                     {"angles", options.base.world.angles}};
  summary["tolerance"] = {{"xy_m", options.base.tolerance.xy_m},
                          {"theta_deg", options.base.tolerance.theta_deg}};
  std::map<std::string,
           std::pair<std::vector<std::vector<double>>, std::vector<std::vector<double>>>>
      curves;
  const std::string slice_path = options.out_dir + "/.slice.log";
  for (int r = 0; r < runs; ++r) {
    Status sliced =
        WriteLogSlice(input.log_path, options.base.world.sensor, starts[r], length, slice_path);
    if (!sliced.ok()) return sliced.error();
    for (std::size_t p = 0; p < policies.size(); ++p) {
      const std::string& name = policies[p].first;
      LocalizeOptions run = options.base;
      run.input.log_path = slice_path;
      run.sensing = policies[p].second;
      run.seed = options.base.seed + r;
      run.input.max_steps = length;
      run.outputs = LocalizeOutputs();
      std::vector<double> entropy(length, std::nan("")), error(length, std::nan(""));
      const std::string label = name + " from scan " + std::to_string(starts[r]);
      const int run_index = static_cast<int>(r * policies.size() + p) + 1;
      const int total_runs = static_cast<int>(runs * policies.size());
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
      summary[name]["runs"].push_back({{"start_scan", starts[r]},
                                       {"steps", s.steps},
                                       {"first_within_step", OrNull(s.metrics.first_within_step)},
                                       {"converged_step", OrNull(s.metrics.converged_step)},
                                       {"final_entropy", s.final_entropy},
                                       {"error_final", s.ErrorFinalJson()}});
      for (int i = 0; i < length; ++i) {
        char row[160];
        std::snprintf(row, sizeof(row), "%s,%d,%d,%d,", name.c_str(), r + 1, starts[r], i + 1);
        csv += row;
        csv += CsvCell(entropy[i], "%.6f") + "," + CsvCell(error[i], "%.4f");
        csv += ",1\n";
      }
      curves[name].first.push_back(entropy);
      curves[name].second.push_back(error);
    }
  }
  std::remove(slice_path.c_str());
  Status written = WriteTextFileAtomically(options.out_dir + "/active_sensing.csv", csv);
  if (!written.ok()) return written.error();

  std::vector<double> x(length);
  for (int i = 0; i < length; ++i) x[i] = i + 1;
  std::vector<PlotSeries> entropy_series, error_series;
  for (const auto& [name, policy] : policies) {
    (void)policy;
    const MeanCurve entropy = MeanOverRuns(curves[name].first, length);
    const MeanCurve error = MeanOverRuns(curves[name].second, length);
    summary[name]["entropy_mean"] = CurveJson(entropy.mean);
    summary[name]["entropy_std"] = CurveJson(entropy.stddev);
    summary[name]["error_xy_mean"] = CurveJson(error.mean);
    summary[name]["error_xy_std"] = CurveJson(error.stddev);
    // Runs within tolerance (position) at the last reading.
    int within = 0, with_truth = 0;
    for (const auto& run : curves[name].second) {
      if (!run.empty() && std::isfinite(run.back())) {
        ++with_truth;
        within += run.back() <= options.base.tolerance.xy_m;
      }
    }
    summary[name]["runs_within_xy_at_end"] = within;
    summary[name]["runs_with_truth"] = with_truth;
    result.policies.push_back(PolicyCurves{name, entropy, error, within, with_truth});
    const std::string legend = name == "entropy" ? "active (min expected entropy)" : "random";
    entropy_series.push_back(PlotSeries{legend, x, entropy.mean, entropy.stddev, {}});
    error_series.push_back(PlotSeries{legend, x, error.mean, error.stddev, {}});
  }
  nlohmann::json plots = nlohmann::json::array();
  PlotOptions plot_options;
  plot_options.x_label = "number of readings (one beam each)";
  plot_options.title = "Entropy of the belief, mean +- std over " + std::to_string(runs) + " runs";
  plot_options.y_label = "entropy (nats)";
  Status ok = WritePlotPng(options.out_dir + "/entropy.png", entropy_series, plot_options);
  if (!ok.ok()) return ok.error();
  plots.push_back("entropy.png");
  plot_options.title =
      "Position error of the estimate, mean +- std over " + std::to_string(runs) + " runs";
  plot_options.y_label = "error (m)";
  ok = WritePlotPng(options.out_dir + "/error_xy.png", error_series, plot_options);
  if (ok.ok())
    plots.push_back("error_xy.png");
  else if (progress)
    progress(StudyProgress{runs, runs, "", length, length, "error_xy.png: " + ok.error().message});
  summary["plots"] = plots;
  written = WriteTextFileAtomically(options.out_dir + "/summary.json", summary.dump(2) + "\n");
  if (!written.ok()) return written.error();
  return result;
}

}  // namespace amloc
