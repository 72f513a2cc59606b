#include "engine/app/navigation_assembly.h"

#include <algorithm>
#include <cstdio>

#include "engine/app/json_file.h"
#include "engine/io/atomic_file.h"
#include "engine/io/json_optional.h"

namespace amloc {
namespace {

using Json = nlohmann::json;

// Returns the q-quantile of `values` (0 ≤ q ≤ 1), interpolating between order statistics.
double Quantile(std::vector<double> values, double q) {
  std::sort(values.begin(), values.end());
  const double at = q * static_cast<double>(values.size() - 1);
  const std::size_t below = static_cast<std::size_t>(at);
  const std::size_t above = std::min(below + 1, values.size() - 1);
  const double f = at - static_cast<double>(below);
  return (1 - f) * values[below] + f * values[above];  // the median of an even count: their mean
}

// Returns the median of `values`, or nullopt when there are none.
std::optional<double> Median(const std::vector<double>& values) {
  if (values.empty()) return std::nullopt;
  return Quantile(values, 0.5);
}

// Returns the comparison of policies `a` and `b` over `times`: per run, each policy's
// time to success (unset where it failed or did not run).
PairedComparison Compare(const std::string& a, const std::string& b,
                         const std::vector<std::map<std::string, std::optional<double>>>& times) {
  PairedComparison c;
  c.a = a;
  c.b = b;
  std::vector<double> differences;
  for (const auto& run : times) {
    const auto ta = run.find(a), tb = run.find(b);
    if (ta == run.end() || tb == run.end()) continue;
    if (ta->second && tb->second) {
      ++c.both;
      const double d = *ta->second - *tb->second;
      differences.push_back(d);
      (d < 0 ? c.a_faster : d > 0 ? c.b_faster : c.equal) += 1;
    } else if (ta->second) {
      ++c.only_a;
    } else if (tb->second) {
      ++c.only_b;
    }
  }
  if (!differences.empty()) {
    c.difference_q25 = Quantile(differences, 0.25);
    c.difference_median = Quantile(differences, 0.5);
    c.difference_q75 = Quantile(differences, 0.75);
  }
  return c;
}

Json RowJson(const NavRunRow& r) {
  return {{"policy", r.policy},
          {"start", {r.start.x, r.start.y, r.start.theta}},
          {"time_s", OrNull(r.time_s)},
          {"distance_m", r.distance_m},
          {"scans", r.scans},
          {"decisions", r.decisions},
          {"final_entropy", r.final_entropy},
          {"final_mass_near_truth", r.final_mass_near_truth}};
}

Result<NavRunRow> RowOf(const Json& j, const std::string& path) {
  NavRunRow r;
  std::vector<double> start;
  for (const Status& s :
       {ReadField(j, "policy", path, r.policy), ReadField(j, "start", path, start),
        ReadOptionalField(j, "time_s", path, r.time_s),
        ReadField(j, "distance_m", path, r.distance_m), ReadField(j, "scans", path, r.scans),
        ReadField(j, "decisions", path, r.decisions),
        ReadField(j, "final_entropy", path, r.final_entropy),
        ReadField(j, "final_mass_near_truth", path, r.final_mass_near_truth)}) {
    if (!s.ok()) return s.error();
  }
  if (start.size() != 3) return MakeError(path, 0, "start", "must hold x, y, theta");
  r.start = {start[0], start[1], start[2]};
  return r;
}

// Reads the record of run `run` from `dir`.
Result<NavRunRecord> ReadNavRecord(const std::string& dir, int run) {
  const std::string path = dir + "/" + RunRecordName(run);
  Result<Json> read = ReadJsonFile(path);
  if (!read.ok()) return read.error();
  NavRunRecord record;
  std::vector<Json> rows;
  for (const Status& s : {ReadField(read.value(), "run", path, record.run),
                          ReadField(read.value(), "rows", path, rows)}) {
    if (!s.ok()) return s.error();
  }
  if (record.run != run) return MakeError(path, 0, "run", "is not " + std::to_string(run));
  for (const Json& j : rows) {
    Result<NavRunRow> row = RowOf(j, path);
    if (!row.ok()) return row.error();
    record.rows.push_back(std::move(row).value());
  }
  return record;
}

}  // namespace

double PolicyTally::SuccessRate() const {
  return runs > 0 ? static_cast<double>(success) / runs : 0.0;
}

std::optional<double> PolicyTally::TimeMedian() const { return Median(times); }

std::optional<double> PolicyTally::DistanceMedian() const { return Median(distances); }

Json PoliciesJson(const std::map<std::string, PolicyTally>& policies) {
  Json by_policy = Json::object();
  for (const auto& [name, t] : policies) {
    by_policy[name] = {{"runs", t.runs},
                       {"success", t.success},
                       {"success_rate", t.SuccessRate()},
                       {"time_s_median", OrNull(t.TimeMedian())},
                       {"distance_m_median", OrNull(t.DistanceMedian())}};
  }
  return by_policy;
}

Json PairedJson(const std::vector<PairedComparison>& paired) {
  Json list = Json::array();
  for (const PairedComparison& c : paired) {
    Json difference = nullptr;
    if (c.difference_median) {
      difference = {
          {"q25", *c.difference_q25}, {"median", *c.difference_median}, {"q75", *c.difference_q75}};
    }
    list.push_back({{"a", c.a},
                    {"b", c.b},
                    {"both_succeeded", c.both},
                    {"a_faster", c.a_faster},
                    {"b_faster", c.b_faster},
                    {"equal", c.equal},
                    {"only_a", c.only_a},
                    {"only_b", c.only_b},
                    {"time_difference_s", difference}});
  }
  return list;
}

Status WriteNavRecord(const std::string& dir, const NavRunRecord& record) {
  Json rows = Json::array();
  for (const NavRunRow& r : record.rows) rows.push_back(RowJson(r));
  const Json j = {{"run", record.run}, {"rows", rows}};
  return WriteTextFileAtomically(dir + "/" + RunRecordName(record.run), j.dump(2) + "\n");
}

Result<NavigationTallies> AssembleNavigationExperiment(const std::string& dir, int runs,
                                                       const Json& settings) {
  NavigationTallies result;
  std::map<std::string, PolicyTally>& tallies = result.policies;
  std::vector<std::string> order;  // the policies in the order they ran
  std::vector<std::map<std::string, std::optional<double>>> times;
  std::string csv =
      "run,policy,start_x,start_y,start_theta_deg,success,time_s,distance_m,scans,decisions,final_"
      "entropy,final_mass_near_truth\n";
  for (int run = 1; run <= runs; ++run) {
    Result<NavRunRecord> record = ReadNavRecord(dir, run);
    if (!record.ok()) return record.error();
    times.emplace_back();
    for (const NavRunRow& r : record.value().rows) {
      if (std::find(order.begin(), order.end(), r.policy) == order.end()) order.push_back(r.policy);
      times.back()[r.policy] = r.time_s;
      PolicyTally& t = tallies[r.policy];
      ++t.runs;
      if (r.time_s) {
        ++t.success;
        t.times.push_back(*r.time_s);
        t.distances.push_back(r.distance_m);
      }
      char row[400];
      std::snprintf(row, sizeof(row), "%d,%s,%.3f,%.3f,%.1f,%d,%s,%.2f,%d,%d,%.4f,%.4f\n", run,
                    r.policy.c_str(), r.start.x, r.start.y, RadiansToDegrees(r.start.theta),
                    r.time_s ? 1 : 0, r.time_s ? std::to_string(*r.time_s).c_str() : "",
                    r.distance_m, r.scans, r.decisions, r.final_entropy, r.final_mass_near_truth);
      csv += row;
    }
  }
  for (std::size_t i = 0; i < order.size(); ++i) {
    for (std::size_t j = i + 1; j < order.size(); ++j) {
      result.paired.push_back(Compare(order[i], order[j], times));
    }
  }
  Json summary = settings;
  summary["policies"] = PoliciesJson(tallies);
  summary["paired"] = PairedJson(result.paired);
  for (const auto& [path, text] : {std::pair<std::string, std::string>{dir + "/runs.csv", csv},
                                   {dir + "/summary.json", summary.dump(2) + "\n"}}) {
    Status written = WriteTextFileAtomically(path, text);
    if (!written.ok()) return written.error();
  }
  return result;
}

}  // namespace amloc
