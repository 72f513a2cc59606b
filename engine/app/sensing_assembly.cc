#include "engine/app/sensing_assembly.h"

#include <cmath>
#include <cstdio>

#include "engine/app/json_file.h"
#include "engine/io/atomic_file.h"
#include "engine/io/plot.h"

namespace amloc {
namespace {

using Json = nlohmann::json;
using PolicyRuns = std::vector<std::vector<SensingStep>>;  // by run, then step

// Returns one policy's steps as columns of exact numbers.
Json StepsJson(const std::vector<SensingStep>& steps) {
  Json sensor = Json::array(), entropy = Json::array(), xy = Json::array(), theta = Json::array();
  for (const SensingStep& s : steps) {
    sensor.push_back(s.sensor);
    entropy.push_back(s.entropy);
    xy.push_back(s.l1_xy);
    theta.push_back(s.l1_theta_deg);
  }
  return {{"sensor", sensor}, {"entropy", entropy}, {"l1_xy_m", xy}, {"l1_theta_deg", theta}};
}

// Returns the validation columns of a run.
Json ValidationJson(const RankingValidation& v) {
  return {{"deviation_nats", v.deviation_nats}, {"fell_back", v.fell_back}};
}

// Reads a run's validation columns (none where the run was not validated).
Result<RankingValidation> ValidationOf(const Json& record, const std::string& path) {
  RankingValidation v;
  if (!record.contains("validation")) return v;
  Json j;
  for (const Status& s : {ReadField(record, "validation", path, j),
                          ReadField(j, "deviation_nats", path, v.deviation_nats),
                          ReadField(j, "fell_back", path, v.fell_back)}) {
    if (!s.ok()) return s.error();
  }
  if (v.fell_back.size() != v.deviation_nats.size())
    return MakeError(path, 0, "fell_back", "not as long as deviation_nats");
  return v;
}

// Returns summary.json's `validation` over every run's readings, or null when
// no run was validated.
Json ValidationSummary(const std::vector<RankingValidation>& runs) {
  int readings = 0, fallbacks = 0;
  double worst = 0, sum = 0;
  for (const RankingValidation& v : runs) {
    for (std::size_t i = 0; i < v.deviation_nats.size(); ++i) {
      ++readings;
      fallbacks += v.fell_back[i];
      worst = std::max(worst, v.deviation_nats[i]);
      sum += v.deviation_nats[i];
    }
  }
  if (readings == 0) return nullptr;
  return {{"reference", "exhaustive"},
          {"readings", readings},
          {"max_abs_deviation_nats", worst},
          {"mean_abs_deviation_nats", sum / readings},
          {"gaussian_fallbacks", fallbacks}};
}

// Reads one policy's columns; an error names the file and the policy.
Result<std::vector<SensingStep>> StepsOf(const Json& j, const std::string& path) {
  std::vector<int> sensor;
  std::vector<double> entropy, xy, theta;
  for (const Status& s :
       {ReadField(j, "sensor", path, sensor), ReadField(j, "entropy", path, entropy),
        ReadField(j, "l1_xy_m", path, xy), ReadField(j, "l1_theta_deg", path, theta)}) {
    if (!s.ok()) return s.error();
  }
  if (entropy.size() != sensor.size() || xy.size() != sensor.size() ||
      theta.size() != sensor.size()) {
    return MakeError(path, 0, "sensor", "columns of different lengths");
  }
  std::vector<SensingStep> steps(sensor.size());
  for (std::size_t i = 0; i < steps.size(); ++i)
    steps[i] = {sensor[i], entropy[i], xy[i], theta[i]};
  return steps;
}

// Writes one policy's records as CSV.
Status WritePolicyCsv(const std::string& path, const PolicyRuns& runs) {
  std::string text = "run,step,sensor,entropy,l1_xy_m,l1_theta_deg\n";
  char row[160];
  for (std::size_t r = 0; r < runs.size(); ++r) {
    for (std::size_t i = 0; i < runs[r].size(); ++i) {
      const SensingStep& s = runs[r][i];
      std::snprintf(row, sizeof(row), "%zu,%zu,%d,%.6f,%.5f,%.4f\n", r + 1, i, s.sensor, s.entropy,
                    s.l1_xy, s.l1_theta_deg);
      text += row;
    }
  }
  return WriteTextFileAtomically(path, text);
}

// Returns the mean and standard deviation over runs of `field` at each step.
template <typename Field>
MeanCurve Aggregate(const PolicyRuns& runs, Field field) {
  MeanCurve series;
  const std::size_t steps = runs.front().size();
  for (std::size_t i = 0; i < steps; ++i) {
    double sum = 0, sum2 = 0;
    for (const auto& run : runs) {
      sum += field(run[i]);
      sum2 += field(run[i]) * field(run[i]);
    }
    const double n = static_cast<double>(runs.size());
    const double mean = sum / n;
    series.mean.push_back(mean);
    series.stddev.push_back(std::sqrt(std::max(0.0, sum2 / n - mean * mean)));
    series.count.push_back(static_cast<int>(runs.size()));
  }
  return series;
}

Status PlotBoth(const std::string& dir, const std::string& stem, FigureFormat format,
                const std::string& title, const std::string& y_label, const MeanCurve& active,
                const MeanCurve& random) {
  std::vector<double> x(active.mean.size());
  for (std::size_t i = 0; i < x.size(); ++i) x[i] = static_cast<double>(i);
  PlotOptions options;
  options.title = title;
  options.x_label = "number of sonar readings";
  options.y_label = y_label;
  options.band_note = "shaded: ± 1 std over the runs";
  return WritePlot(dir + "/" + FigureFileName(stem, format),
                   {PlotSeries{"active (min expected entropy)", x, active.mean, active.stddev, {}},
                    PlotSeries{"random", x, random.mean, random.stddev, {}}},
                   options, format);
}

// Reads the record of run `run` from `dir`.
Result<SensingRunRecord> ReadSensingRecord(const std::string& dir, int run) {
  const std::string path = dir + "/" + RunRecordName(run);
  Result<Json> read = ReadJsonFile(path);
  if (!read.ok()) return read.error();
  SensingRunRecord record;
  Status field = ReadField(read.value(), "run", path, record.run);
  if (!field.ok()) return field.error();
  if (record.run != run) return MakeError(path, 0, "run", "is not " + std::to_string(run));
  for (std::size_t p = 0; p < kSensingExperimentPolicies.size(); ++p) {
    Json policy;
    field = ReadField(read.value(), kSensingExperimentPolicies[p], path, policy);
    if (!field.ok()) return field.error();
    Result<std::vector<SensingStep>> steps = StepsOf(policy, path);
    if (!steps.ok()) return steps.error();
    record.policies[p] = std::move(steps).value();
  }
  Result<RankingValidation> validation = ValidationOf(read.value(), path);
  if (!validation.ok()) return validation.error();
  record.validation = std::move(validation).value();
  return record;
}

}  // namespace

Status WriteSensingRecord(const std::string& dir, const SensingRunRecord& record) {
  Json j = {{"run", record.run}};
  for (std::size_t p = 0; p < kSensingExperimentPolicies.size(); ++p) {
    j[kSensingExperimentPolicies[p]] = StepsJson(record.policies[p]);
  }
  if (!record.validation.deviation_nats.empty())
    j["validation"] = ValidationJson(record.validation);
  return WriteTextFileAtomically(dir + "/" + RunRecordName(record.run), j.dump() + "\n");
}

Result<SensingExperimentResult> AssembleSensingExperiment(const std::string& dir, int runs,
                                                          const Json& settings,
                                                          FigureFormat format) {
  std::array<PolicyRuns, 2> records;
  std::vector<RankingValidation> validations;
  for (int run = 1; run <= runs; ++run) {
    Result<SensingRunRecord> record = ReadSensingRecord(dir, run);
    if (!record.ok()) return record.error();
    validations.push_back(std::move(record.value().validation));
    for (std::size_t p = 0; p < records.size(); ++p) {
      if (run > 1 && record.value().policies[p].size() != records[p].front().size()) {
        return MakeError(dir + "/" + RunRecordName(run), 0, kSensingExperimentPolicies[p],
                         "holds a different number of steps than run 1");
      }
      records[p].push_back(std::move(record.value().policies[p]));
    }
  }
  SensingExperimentResult result;
  result.summary = settings;
  MeanCurve entropy[2], xy[2], theta[2];
  const Json validation = ValidationSummary(validations);  // of the entropy policy's rankings
  for (std::size_t p = 0; p < records.size(); ++p) {
    const std::string name = kSensingExperimentPolicies[p];
    Status written = WritePolicyCsv(dir + "/" + name + ".csv", records[p]);
    if (!written.ok()) return written.error();
    entropy[p] = Aggregate(records[p], [](const SensingStep& s) { return s.entropy; });
    xy[p] = Aggregate(records[p], [](const SensingStep& s) { return s.l1_xy; });
    theta[p] = Aggregate(records[p], [](const SensingStep& s) { return s.l1_theta_deg; });
    result.summary[name] = {{"entropy_mean", entropy[p].mean}, {"entropy_std", entropy[p].stddev},
                            {"l1_xy_mean", xy[p].mean},        {"l1_xy_std", xy[p].stddev},
                            {"l1_theta_mean", theta[p].mean},  {"l1_theta_std", theta[p].stddev}};
    if (name == "entropy" && !validation.is_null()) result.summary[name]["validation"] = validation;
    result.policies.push_back(SensingPolicyCurves{name, entropy[p], xy[p], theta[p]});
  }
  for (const Status& s : {PlotBoth(dir, "entropy", format, "Entropy of the belief",
                                   "entropy (nats)", entropy[0], entropy[1]),
                          PlotBoth(dir, "error_xy", format, "Belief-weighted position error",
                                   "L1 error (m)", xy[0], xy[1]),
                          PlotBoth(dir, "error_theta", format, "Belief-weighted heading error",
                                   "L1 error (deg)", theta[0], theta[1])}) {
    if (!s.ok()) return s.error();
  }
  Status written = WriteTextFileAtomically(dir + "/summary.json", result.summary.dump(2) + "\n");
  if (!written.ok()) return written.error();
  return result;
}

}  // namespace amloc
