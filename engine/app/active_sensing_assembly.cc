#include "engine/app/active_sensing_assembly.h"

#include <cmath>
#include <cstdio>

#include "engine/app/json_file.h"
#include "engine/app/shard.h"
#include "engine/io/atomic_file.h"
#include "engine/io/plot.h"

namespace amloc {
namespace {

using Json = nlohmann::json;

// Returns `v` formatted for a CSV cell, or an empty cell when it is not finite.
std::string CsvCell(double v, const char* format) {
  if (!std::isfinite(v)) return "";
  char text[48];
  std::snprintf(text, sizeof(text), format, v);
  return text;
}

// Returns the curve as a JSON array with null where it is not finite.
Json CurveJson(const std::vector<double>& values) {
  Json out = Json::array();
  for (double v : values) out.push_back(std::isfinite(v) ? Json(v) : Json(nullptr));
  return out;
}

// Reads a curve written by CurveJson (null as NaN); an error names `file` and `key`.
Status ReadCurve(const Json& j, const std::string& key, const std::string& file,
                 std::vector<double>& curve) {
  std::vector<Json> cells;
  Status read = ReadField(j, key, file, cells);
  if (!read.ok()) return read;
  curve.clear();
  for (const Json& cell : cells) {
    if (!cell.is_null() && !cell.is_number()) return MakeError(file, 0, key, "not a number");
    curve.push_back(cell.is_null() ? std::nan("") : cell.get<double>());
  }
  return Status();
}

// Reads the record of run `run` from `dir`, `readings` long.
Result<ReplayRecord> ReadReplayRecord(const std::string& dir, int run, int readings) {
  const std::string path = dir + "/" + RunRecordName(run);
  Result<Json> read = ReadJsonFile(path);
  if (!read.ok()) return read.error();
  const Json& j = read.value();
  ReplayRecord record;
  for (const Status& s : {ReadField(j, "run", path, record.run),
                          ReadField(j, "start_scan", path, record.start_scan)}) {
    if (!s.ok()) return s.error();
  }
  if (record.run != run) return MakeError(path, 0, "run", "is not " + std::to_string(run));
  for (std::size_t p = 0; p < kReplayPolicies.size(); ++p) {
    Json policy;
    ReplayCurves& c = record.policies[p];
    for (const Status& s : {ReadField(j, kReplayPolicies[p], path, policy),
                            ReadCurve(policy, "entropy", path, c.entropy),
                            ReadCurve(policy, "error_xy_m", path, c.error_xy),
                            ReadField(policy, "run", path, c.run)}) {
      if (!s.ok()) return s.error();
    }
    if (static_cast<int>(c.entropy.size()) != readings ||
        static_cast<int>(c.error_xy.size()) != readings) {
      return MakeError(path, 0, kReplayPolicies[p],
                       "curves not " + std::to_string(readings) + " long");
    }
  }
  return record;
}

}  // namespace

Status WriteReplayRecord(const std::string& dir, const ReplayRecord& record) {
  Json j = {{"run", record.run}, {"start_scan", record.start_scan}};
  for (std::size_t p = 0; p < kReplayPolicies.size(); ++p) {
    const ReplayCurves& c = record.policies[p];
    j[kReplayPolicies[p]] = {
        {"entropy", CurveJson(c.entropy)}, {"error_xy_m", CurveJson(c.error_xy)}, {"run", c.run}};
  }
  return WriteTextFileAtomically(dir + "/" + RunRecordName(record.run), j.dump() + "\n");
}

Result<ActiveSensingStudyResult> AssembleActiveSensingStudy(
    const std::string& dir, int runs, const Json& settings, FigureFormat format,
    const std::function<void(const std::string&)>& warn) {
  ActiveSensingStudyResult result;
  Json& summary = result.summary;
  summary = settings;
  Json tolerance;
  double tolerance_xy_m = 0;
  for (const Status& s : {ReadField(settings, "readings", "settings", result.readings),
                          ReadField(settings, "start_scans", "settings", result.start_scans),
                          ReadField(settings, "tolerance", "settings", tolerance),
                          ReadField(tolerance, "xy_m", "settings", tolerance_xy_m)}) {
    if (!s.ok()) return s.error();
  }
  const int length = result.readings;
  std::array<std::vector<std::vector<double>>, 2> entropies, errors;
  std::string csv = "policy,run,start_scan,reading,entropy,error_xy_m,sensor_readings_used\n";
  for (std::size_t p = 0; p < kReplayPolicies.size(); ++p) {
    summary[kReplayPolicies[p]]["runs"] = Json::array();
  }
  std::vector<ReplayRecord> records;
  for (int r = 1; r <= runs; ++r) {
    Result<ReplayRecord> record = ReadReplayRecord(dir, r, length);
    if (!record.ok()) return record.error();
    records.push_back(std::move(record).value());
  }
  // The CSV runs over the policies within each run, as the replays ran.
  for (const ReplayRecord& record : records) {
    for (std::size_t p = 0; p < kReplayPolicies.size(); ++p) {
      const ReplayCurves& c = record.policies[p];
      summary[kReplayPolicies[p]]["runs"].push_back(c.run);
      for (int i = 0; i < length; ++i) {
        char row[160];
        std::snprintf(row, sizeof(row), "%s,%d,%d,%d,", kReplayPolicies[p], record.run,
                      record.start_scan, i + 1);
        csv += row;
        csv += CsvCell(c.entropy[i], "%.6f") + "," + CsvCell(c.error_xy[i], "%.4f") + ",1\n";
      }
      entropies[p].push_back(c.entropy);
      errors[p].push_back(c.error_xy);
    }
  }
  Status written = WriteTextFileAtomically(dir + "/active_sensing.csv", csv);
  if (!written.ok()) return written.error();

  std::vector<double> x(length);
  for (int i = 0; i < length; ++i) x[i] = i + 1;
  std::vector<PlotSeries> entropy_series, error_series;
  for (std::size_t p = 0; p < kReplayPolicies.size(); ++p) {
    const std::string name = kReplayPolicies[p];
    const MeanCurve entropy = MeanOverRuns(entropies[p], length);
    const MeanCurve error = MeanOverRuns(errors[p], length);
    summary[name]["entropy_mean"] = CurveJson(entropy.mean);
    summary[name]["entropy_std"] = CurveJson(entropy.stddev);
    summary[name]["error_xy_mean"] = CurveJson(error.mean);
    summary[name]["error_xy_std"] = CurveJson(error.stddev);
    // Runs within tolerance (position) at the last reading.
    int within = 0, with_truth = 0;
    for (const auto& run : errors[p]) {
      if (!run.empty() && std::isfinite(run.back())) {
        ++with_truth;
        within += run.back() <= tolerance_xy_m;
      }
    }
    summary[name]["runs_within_xy_at_end"] = within;
    summary[name]["runs_with_truth"] = with_truth;
    result.policies.push_back(PolicyCurves{name, entropy, error, within, with_truth});
    const std::string legend = name == "entropy" ? "active (min expected entropy)" : "random";
    entropy_series.push_back(PlotSeries{legend, x, entropy.mean, entropy.stddev, {}});
    error_series.push_back(PlotSeries{legend, x, error.mean, error.stddev, {}});
  }
  Json plots = Json::array();
  PlotOptions plot_options;
  plot_options.x_label = "number of readings (one beam each)";
  plot_options.band_note = "shaded: ± 1 std over " + std::to_string(runs) + " runs";
  plot_options.title = "Entropy of the belief (mean)";
  plot_options.y_label = "entropy (nats)";
  const std::string entropy_plot = FigureFileName("entropy", format);
  Status ok = WritePlot(dir + "/" + entropy_plot, entropy_series, plot_options, format);
  if (!ok.ok()) return ok.error();
  plots.push_back(entropy_plot);
  plot_options.title = "Position error of the estimate (mean)";
  plot_options.y_label = "error (m)";
  const std::string error_plot = FigureFileName("error_xy", format);
  ok = WritePlot(dir + "/" + error_plot, error_series, plot_options, format);
  if (ok.ok()) {
    plots.push_back(error_plot);
  } else if (warn) {
    warn(error_plot + ": " + ok.error().message);
  }
  summary["plots"] = plots;
  written = WriteTextFileAtomically(dir + "/summary.json", summary.dump(2) + "\n");
  if (!written.ok()) return written.error();
  return result;
}

}  // namespace amloc
