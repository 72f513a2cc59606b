#include "engine/app/resolution_study.h"

#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <map>
#include <memory>
#include <set>
#include <sstream>

#include "engine/app/memory_budget.h"
#include "engine/app/scan_assembler.h"
#include "engine/io/atomic_file.h"
#include "engine/io/plot.h"
#include "engine/map/grid_map.h"
#include "engine/map/map_loader.h"
#include "engine/sensor/range_table.h"

namespace amloc {
namespace {

using Clock = std::chrono::steady_clock;

Status MakeDirectory(const std::string& dir) {
  if (dir.empty()) return MakeError("", 0, "--out", "no output directory");
  if (::mkdir(dir.c_str(), 0755) != 0 && errno != EEXIST) {
    return MakeError(dir, 0, "--out", "cannot create directory");
  }
  return Status();
}

// Peak resident memory of one run: Linux resets the high-water mark on request.
void ResetPeakResident() {
  if (std::FILE* f = std::fopen("/proc/self/clear_refs", "w")) {
    std::fputs("5", f);
    std::fclose(f);
  }
}

// Returns VmHWM of this process in bytes (0 when unknown).
std::uint64_t PeakResidentSinceReset() {
  std::ifstream status("/proc/self/status");
  std::string line;
  while (std::getline(status, line)) {
    if (line.rfind("VmHWM:", 0) == 0) return std::stoull(line.substr(6)) * 1024;
  }
  return 0;
}

std::optional<double> NumberOf(const nlohmann::json& j) {
  if (j.is_number()) return j.get<double>();
  return std::nullopt;
}
std::optional<int> IntOf(const nlohmann::json& j) {
  if (j.is_number()) return j.get<int>();
  return std::nullopt;
}
nlohmann::json ToJson(const std::optional<double>& v) {
  return v ? nlohmann::json(*v) : nlohmann::json(nullptr);
}
nlohmann::json ToJson(const std::optional<int>& v) {
  return v ? nlohmann::json(*v) : nlohmann::json(nullptr);
}

std::string Csv(const std::optional<double>& v, const char* format = "%.6g") {
  if (!v) return "";
  char text[48];
  std::snprintf(text, sizeof(text), format, *v);
  return text;
}
std::string Csv(const std::optional<int>& v) { return v ? std::to_string(*v) : ""; }

std::string GridLabel(double xy_res, int angles) {
  char text[64];
  std::snprintf(text, sizeof(text), "%g m x %d", xy_res, angles);
  return text;
}

// Splits a line at whitespace.
std::vector<std::string> Tokens(const std::string& line) {
  std::istringstream in(line);
  std::vector<std::string> tokens;
  std::string token;
  while (in >> token) tokens.push_back(token);
  return tokens;
}

// Whether a log line's first token starts a scan of `kind`.
bool IsScanMessage(const std::string& name, SensorKind kind) {
  if (kind == SensorKind::kSonar) return name == "SONAR";
  return name == "FLASER" || name == "ROBOTLASER1" || name == "L";
}

bool IsHeaderLine(const std::string& name) {
  return name.empty() || name[0] == '#' || name == "PARAM";
}

// The log's lines, each tagged with the 0-based scan it belongs to (−1 before the first).
struct TaggedLine {
  std::string text;
  std::vector<std::string> tokens;
  int scan = -1;
  int number = 0;  // 1-based line number
};

Result<std::vector<TaggedLine>> ReadTaggedLines(const std::string& path, SensorKind kind) {
  Result<std::unique_ptr<LineSource>> source = OpenLineSource(path);
  if (!source.ok()) return source.error();
  std::vector<TaggedLine> lines;
  int scan = -1, number = 0;
  while (std::optional<std::string> line = source.value()->NextLine()) {
    TaggedLine tagged;
    tagged.text = *line;
    tagged.tokens = Tokens(*line);
    tagged.number = ++number;
    if (!tagged.tokens.empty() && IsScanMessage(tagged.tokens[0], kind)) ++scan;
    tagged.scan = scan;
    lines.push_back(std::move(tagged));
  }
  if (!source.value()->status().ok()) return source.value()->status().error();
  return lines;
}

Status WriteLines(const std::string& out, const std::vector<std::string>& lines) {
  std::string text;
  for (const std::string& line : lines) text += line + "\n";
  return WriteTextFileAtomically(out, text);
}

// Returns the rig that RunLocalize will build from the log's first scan, or an error.
Result<SensorRig> FirstScanRig(const LocalizeOptions& options) {
  Result<std::unique_ptr<LogReader>> reader = LogReader::Open(options.log_path, options.log_format);
  if (!reader.ok()) return reader.error();
  ScanAssembler assembler(options.sensor);
  while (true) {
    Result<std::optional<LogRecord>> next = reader.value()->Next();
    if (!next.ok()) continue;  // RunLocalize skips malformed lines too
    std::optional<ScanEvent> scan =
        next.value() ? assembler.Add(*next.value()) : assembler.Finish();
    if (scan) {
      if (const auto* laser = std::get_if<LaserRecord>(&scan->source)) {
        return LaserRigFromRecord(*laser, options.laser);
      }
      const auto& sonar = std::get<SonarRecord>(scan->source);
      if (!sonar.sensor_poses.empty()) return SonarRigFromRecord(sonar, options.sonar);
      return MakeSonarRing(options.sonar);
    }
    if (!next.value()) break;
  }
  if (!reader.value()->source_status().ok()) return reader.value()->source_status().error();
  return MakeError(options.log_path, 0, "",
                   "no " + SensorKindName(options.sensor) + " scans in the log");
}

// Mean and standard deviation per index over runs (NaN entries skipped).
struct Curve {
  std::vector<double> mean, stddev;
  std::vector<int> count;
};

Curve MeanCurve(const std::vector<std::vector<double>>& runs, int length) {
  Curve curve;
  curve.mean.assign(length, std::nan(""));
  curve.stddev.assign(length, std::nan(""));
  curve.count.assign(length, 0);
  for (int i = 0; i < length; ++i) {
    double sum = 0, sum2 = 0;
    int n = 0;
    for (const auto& run : runs) {
      if (i < static_cast<int>(run.size()) && std::isfinite(run[i])) {
        sum += run[i];
        sum2 += run[i] * run[i];
        ++n;
      }
    }
    curve.count[i] = n;
    if (n == 0) continue;
    curve.mean[i] = sum / n;
    curve.stddev[i] = std::sqrt(std::max(0.0, sum2 / n - curve.mean[i] * curve.mean[i]));
  }
  return curve;
}

nlohmann::json CurveJson(const std::vector<double>& values) {
  nlohmann::json out = nlohmann::json::array();
  for (double v : values)
    out.push_back(std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr));
  return out;
}

}  // namespace

std::optional<double> LogLogSlope(const std::vector<double>& x, const std::vector<double>& y) {
  std::vector<double> lx, ly;
  std::set<double> distinct;
  for (std::size_t i = 0; i < x.size() && i < y.size(); ++i) {
    if (std::isfinite(x[i]) && std::isfinite(y[i]) && x[i] > 0 && y[i] > 0) {
      lx.push_back(std::log(x[i]));
      ly.push_back(std::log(y[i]));
      distinct.insert(x[i]);
    }
  }
  if (distinct.size() < 2) return std::nullopt;
  const double n = static_cast<double>(lx.size());
  double mx = 0, my = 0;
  for (std::size_t i = 0; i < lx.size(); ++i) mx += lx[i], my += ly[i];
  mx /= n;
  my /= n;
  double sxy = 0, sxx = 0;
  for (std::size_t i = 0; i < lx.size(); ++i) {
    sxy += (lx[i] - mx) * (ly[i] - my);
    sxx += (lx[i] - mx) * (lx[i] - mx);
  }
  return sxy / sxx;
}

Result<int> CountLogScans(const std::string& path, LogFormat format, SensorKind kind) {
  Result<std::unique_ptr<LogReader>> reader = LogReader::Open(path, format);
  if (!reader.ok()) return reader.error();
  ScanAssembler assembler(kind);
  int scans = 0;
  while (true) {
    Result<std::optional<LogRecord>> next = reader.value()->Next();
    if (!next.ok()) continue;
    std::optional<ScanEvent> scan =
        next.value() ? assembler.Add(*next.value()) : assembler.Finish();
    scans += scan.has_value();
    if (!next.value()) break;
  }
  if (!reader.value()->source_status().ok()) return reader.value()->source_status().error();
  return scans;
}

Status WriteLogSlice(const std::string& in, SensorKind kind, int first, int count,
                     const std::string& out) {
  Result<std::vector<TaggedLine>> lines = ReadTaggedLines(in, kind);
  if (!lines.ok()) return lines.error();
  const int end = count > 0 ? first + count : std::numeric_limits<int>::max();
  std::vector<std::string> kept;
  for (const TaggedLine& line : lines.value()) {
    const std::string name = line.tokens.empty() ? "" : line.tokens[0];
    if ((line.scan < first && IsHeaderLine(name)) || (line.scan >= first && line.scan < end)) {
      kept.push_back(line.text);
    }
  }
  return WriteLines(out, kept);
}

Status WriteSplicedLog(const std::string& in, const SpliceSpec& spec, const std::string& out) {
  if (spec.first_begin < 0 || spec.first_end <= spec.first_begin || spec.second_begin < 0 ||
      spec.second_end <= spec.second_begin) {
    return MakeError(in, 0, "splice", "empty or negative piece");
  }
  Result<std::vector<TaggedLine>> read = ReadTaggedLines(in, SensorKind::kLaser);
  if (!read.ok()) return read.error();
  const std::vector<TaggedLine>& lines = read.value();
  const int scans = lines.empty() ? 0 : lines.back().scan + 1;
  if (spec.first_end > scans || spec.second_end > scans) {
    return MakeError(in, 0, "splice", "piece beyond the log's " + std::to_string(scans) + " scans");
  }
  // Where a pose sits in a line: the index of its x field, or −1.
  const auto robot_odom_index = [](const std::vector<std::string>& t) -> int {
    if (t[0] == "FLASER" && t.size() > 2) return 5 + std::stoi(t[1]);
    if (t[0] == "ROBOTLASER1" && t.size() > 9) {
      const int n = std::stoi(t[8]);
      const int n_rem = std::stoi(t.at(9 + n));
      return 13 + n + n_rem;
    }
    return -1;
  };
  const auto pose_at = [](const std::vector<std::string>& t, int i) {
    return Pose2{std::stod(t.at(i)), std::stod(t.at(i + 1)), std::stod(t.at(i + 2))};
  };
  // The two anchor poses and times: the first piece's last scan, the second's first.
  std::optional<Pose2> last_a, first_b;
  std::optional<double> time_a, time_b, time_b_next;
  for (const TaggedLine& line : lines) {
    const auto& t = line.tokens;
    if (t.empty() || !IsScanMessage(t[0], SensorKind::kLaser)) continue;
    const int at = robot_odom_index(t);
    if (at < 0)
      return MakeError(in, line.number, t[0], "splicing needs CARMEN FLASER or ROBOTLASER1 scans");
    try {
      if (line.scan == spec.first_end - 1) {
        last_a = pose_at(t, at);
        time_a = std::stod(t.at(t.size() - 3));
      } else if (line.scan == spec.second_begin) {
        first_b = pose_at(t, at);
        time_b = std::stod(t.at(t.size() - 3));
      } else if (line.scan == spec.second_begin + 1) {
        time_b_next = std::stod(t.at(t.size() - 3));
      }
    } catch (const std::exception&) {
      return MakeError(in, line.number, t[0], "malformed pose or timestamp");
    }
  }
  if (!last_a || !first_b) return MakeError(in, 0, "splice", "anchor scans not found");
  // move = last_a ∘ first_b⁻¹ maps the second piece's odometry frame onto the first's.
  const double c = std::cos(first_b->theta), s = std::sin(first_b->theta);
  const Pose2 first_b_inverse{-c * first_b->x - s * first_b->y, s * first_b->x - c * first_b->y,
                              WrapAngle(-first_b->theta)};
  const Pose2 move = Compose(*last_a, first_b_inverse);
  const double period = time_b_next ? std::max(0.0, *time_b_next - *time_b) : 0.0;
  const double time_shift = *time_a + (period > 0 ? period : 0.1) - *time_b;

  std::vector<std::string> kept;
  for (const TaggedLine& line : lines) {
    const std::string name = line.tokens.empty() ? "" : line.tokens[0];
    const bool header = line.scan < spec.first_begin && IsHeaderLine(name);
    if (header || (line.scan >= spec.first_begin && line.scan < spec.first_end)) {
      kept.push_back(line.text);
      continue;
    }
    if (line.scan < spec.second_begin || line.scan >= spec.second_end || IsHeaderLine(name))
      continue;
    std::vector<std::string> t = line.tokens;
    std::vector<int> poses;  // indices of the x fields of odometry-frame poses
    if (name == "ODOM") {
      poses = {1};
    } else if (name == "FLASER" || name == "ROBOTLASER1") {
      const int robot = robot_odom_index(t);
      poses = {robot - 3, robot};  // laser pose, then robot pose
    } else if (name == "TRUEPOS") {
      poses = {4};
    }
    try {
      for (int i : poses) {
        const Pose2 moved = Compose(move, pose_at(t, i));
        char text[3][32];
        std::snprintf(text[0], sizeof(text[0]), "%.6f", moved.x);
        std::snprintf(text[1], sizeof(text[1]), "%.6f", moved.y);
        std::snprintf(text[2], sizeof(text[2]), "%.6f", moved.theta);
        for (int k = 0; k < 3; ++k) t.at(i + k) = text[k];
      }
      if (t.size() >= 4) {
        for (std::size_t i : {t.size() - 3, t.size() - 1}) {
          char text[32];
          std::snprintf(text, sizeof(text), "%.6f", std::stod(t[i]) + time_shift);
          t[i] = text;
        }
      }
    } catch (const std::exception&) {
      return MakeError(in, line.number, name, "malformed pose or timestamp");
    }
    std::string joined;
    for (const std::string& token : t) joined += (joined.empty() ? "" : " ") + token;
    kept.push_back(joined);
  }
  return WriteLines(out, kept);
}

Result<nlohmann::json> RunResolutionStudy(const ResolutionStudyOptions& options,
                                          const StudyProgressCallback& progress) {
  Status dir = MakeDirectory(options.out_dir);
  if (!dir.ok()) return dir.error();
  if (options.xy_res.empty() || options.angles.empty()) {
    return MakeError("", 0, "--xy-res", "no grid to study");
  }
  Result<OccupancyMap> map = LoadMap(options.base.map_path);
  if (!map.ok()) return map.error();
  auto shared_map = std::make_shared<OccupancyMap>(std::move(map).value());
  Result<SensorRig> rig = FirstScanRig(options.base);
  if (!rig.ok()) return rig.error();
  Result<int> scans =
      CountLogScans(options.base.log_path, options.base.log_format, options.base.sensor);
  if (!scans.ok()) return scans.error();
  const int steps =
      options.base.max_steps > 0 ? std::min(options.base.max_steps, scans.value()) : scans.value();
  const std::uint64_t limit =
      options.base.memory_limit_bytes > 0 ? options.base.memory_limit_bytes : DefaultMemoryLimit();

  // Every grid with its geometry, smallest first.
  struct Planned {
    ResolutionRow row;
    std::optional<GridGeometry> geometry;
  };
  std::vector<Planned> grids;
  for (double res : options.xy_res) {
    for (int angles : options.angles) {
      Planned p;
      p.row.xy_res = res;
      p.row.angles = angles;
      Result<GridMap> grid = BuildGridMap(shared_map, res, angles);
      if (!grid.ok()) {
        p.row.status = "refused";
        p.row.note = grid.error().message;
      } else {
        const GridGeometry& g = grid.value().geometry;
        p.geometry = g;
        p.row.nx = g.nx();
        p.row.ny = g.ny();
        p.row.cells = static_cast<double>(g.cells());
        const RangeTableSet plan = PlanRangeTables(g, rig.value());
        const std::uint64_t needed =
            FilterMemoryBytes(g, static_cast<int>(plan.tables.size()), BytesPerBin(plan.binning));
        p.row.memory_mb = needed / 1048576.0;
        Status fits = CheckMemory(g, needed, limit);
        if (!fits.ok()) {
          p.row.status = "refused";
          p.row.note = fits.error().message;
        }
      }
      grids.push_back(std::move(p));
    }
  }
  std::stable_sort(grids.begin(), grids.end(),
                   [](const Planned& a, const Planned& b) { return a.row.cells < b.row.cells; });

  std::vector<ResolutionRow> rows;
  const int runs = static_cast<int>(grids.size());
  for (int index = 0; index < runs; ++index) {
    ResolutionRow row = grids[index].row;
    const std::string label = GridLabel(row.xy_res, row.angles);
    if (row.status == "refused") {
      if (progress)
        progress(StudyProgress{index + 1, runs, label, steps, steps, "refused: " + row.note});
      rows.push_back(row);
      continue;
    }
    LocalizeOptions run = options.base;
    run.xy_res = row.xy_res;
    run.angles = row.angles;
    run.poses_csv.clear();
    run.summary_json.clear();
    run.belief_out.clear();
    run.png_dir.clear();
    run.memory_limit_bytes = limit;
    // Updates 2–6 are timed from the progress events: the belief is still spread.
    std::vector<Clock::time_point> step_times;
    const ProgressCallback on_step = [&](const LocalizeProgress& p) {
      if (p.stage == LocalizeProgress::Stage::kStep) {
        if (p.step <= 6) step_times.push_back(Clock::now());
        if (progress) progress(StudyProgress{index + 1, runs, label, p.step, steps, ""});
      } else if (p.stage == LocalizeProgress::Stage::kWarning && progress) {
        progress(StudyProgress{index + 1, runs, label, p.step, steps, p.message});
      }
    };
    ResetPeakResident();
    const std::uint64_t rss_before = PeakResidentSinceReset();
    Result<nlohmann::json> summary = RunLocalize(run, on_step);
    if (!summary.ok()) {
      if (summary.error().field != "grid") return summary.error();
      row.status = "refused";
      row.note = summary.error().message;
      if (progress)
        progress(StudyProgress{index + 1, runs, label, steps, steps, "refused: " + row.note});
      rows.push_back(row);
      continue;
    }
    const nlohmann::json& s = summary.value();
    const std::uint64_t peak = PeakResidentSinceReset();
    if (peak > 0 && rss_before > 0) {
      row.peak_rss_mb = peak / 1048576.0;
    } else {
      row.peak_rss_mb = NumberOf(s["peak_rss_mb"]);
    }
    row.steps = s["steps"].get<int>();
    row.per_update_ms = NumberOf(s["timing"]["per_update_ms"]);
    row.model_s = NumberOf(s["timing"]["model_s"]);
    row.total_s = NumberOf(s["timing"]["total_s"]);
    if (step_times.size() >= 2) {
      row.first_updates_ms =
          1000.0 * std::chrono::duration<double>(step_times.back() - step_times.front()).count() /
          (step_times.size() - 1);
    }
    row.first_within_step = IntOf(s["first_within_step"]);
    row.converged_step = IntOf(s["converged_step"]);
    row.fraction_within_after_first = NumberOf(s["fraction_within_after_first"]);
    row.median_error_xy_m = NumberOf(s["median_error_xy_m"]);
    row.final_x = NumberOf(s["final"]["x"]);
    row.final_y = NumberOf(s["final"]["y"]);
    row.final_theta = NumberOf(s["final"]["theta"]);
    row.mode_first_collapsed_step = IntOf(s["mode"]["first_collapsed_step"]);
    row.mode_fraction_collapsed_after_first = NumberOf(s["mode"]["fraction_collapsed_after_first"]);
    rows.push_back(row);
  }

  // resolutions.csv
  std::string csv =
      "xy_res,angles,nx,ny,cells,status,memory_mb,peak_rss_mb,per_update_ms,first_updates_ms,model_"
      "s,"
      "total_s,steps,first_within_step,converged_step,fraction_within_after_first,median_error_xy_"
      "m,"
      "mode_first_collapsed_step,mode_fraction_collapsed_after_first,final_x,final_y,final_theta,"
      "note\n";
  for (const ResolutionRow& r : rows) {
    std::string note = r.note;
    std::replace(note.begin(), note.end(), '"', '\'');
    csv += Csv(std::optional<double>(r.xy_res)) + "," + std::to_string(r.angles) + "," +
           std::to_string(r.nx) + "," + std::to_string(r.ny) + "," +
           Csv(std::optional<double>(r.cells), "%.0f") + "," + r.status + "," +
           Csv(std::optional<double>(r.memory_mb), "%.1f") + "," + Csv(r.peak_rss_mb, "%.1f") +
           "," + Csv(r.per_update_ms, "%.3f") + "," + Csv(r.first_updates_ms, "%.3f") + "," +
           Csv(r.model_s, "%.3f") + "," + Csv(r.total_s, "%.3f") + "," + std::to_string(r.steps) +
           "," + Csv(r.first_within_step) + "," + Csv(r.converged_step) + "," +
           Csv(r.fraction_within_after_first, "%.4f") + "," + Csv(r.median_error_xy_m, "%.4f") +
           "," + Csv(r.mode_first_collapsed_step) + "," +
           Csv(r.mode_fraction_collapsed_after_first, "%.4f") + "," + Csv(r.final_x, "%.3f") + "," +
           Csv(r.final_y, "%.3f") + "," + Csv(r.final_theta, "%.4f") + ",\"" + note + "\"\n";
  }
  Status written = WriteTextFileAtomically(options.out_dir + "/resolutions.csv", csv);
  if (!written.ok()) return written.error();

  // The fits and the summary.
  std::vector<double> cells, per_update, first_updates, memory, peak;
  for (const ResolutionRow& r : rows) {
    if (r.status != "ok") continue;
    cells.push_back(r.cells);
    per_update.push_back(r.per_update_ms.value_or(std::nan("")));
    first_updates.push_back(r.first_updates_ms.value_or(std::nan("")));
    memory.push_back(r.memory_mb);
    peak.push_back(r.peak_rss_mb.value_or(std::nan("")));
  }
  nlohmann::json summary;
  summary["map"] = options.base.map_path;
  summary["log"] = options.base.log_path;
  summary["sensor"] = SensorKindName(options.base.sensor);
  summary["beams"] = rig.value().beams.size();
  summary["updates_per_grid"] = steps;
  summary["memory_limit_gb"] = limit / 1073741824.0;
  summary["fit"] = {{"per_update_ms_vs_cells_slope", ToJson(LogLogSlope(cells, per_update))},
                    {"first_updates_ms_vs_cells_slope", ToJson(LogLogSlope(cells, first_updates))},
                    {"memory_mb_vs_cells_slope", ToJson(LogLogSlope(cells, memory))},
                    {"peak_rss_mb_vs_cells_slope", ToJson(LogLogSlope(cells, peak))}};
  nlohmann::json grid_rows = nlohmann::json::array();
  for (const ResolutionRow& r : rows) {
    grid_rows.push_back(
        {{"xy_res", r.xy_res},
         {"angles", r.angles},
         {"nx", r.nx},
         {"ny", r.ny},
         {"cells", r.cells},
         {"status", r.status},
         {"note", r.note},
         {"memory_mb", r.memory_mb},
         {"peak_rss_mb", ToJson(r.peak_rss_mb)},
         {"per_update_ms", ToJson(r.per_update_ms)},
         {"first_updates_ms", ToJson(r.first_updates_ms)},
         {"model_s", ToJson(r.model_s)},
         {"total_s", ToJson(r.total_s)},
         {"steps", r.steps},
         {"first_within_step", ToJson(r.first_within_step)},
         {"converged_step", ToJson(r.converged_step)},
         {"fraction_within_after_first", ToJson(r.fraction_within_after_first)},
         {"median_error_xy_m", ToJson(r.median_error_xy_m)},
         {"final",
          {{"x", ToJson(r.final_x)}, {"y", ToJson(r.final_y)}, {"theta", ToJson(r.final_theta)}}},
         {"mode_first_collapsed_step", ToJson(r.mode_first_collapsed_step)},
         {"mode_fraction_collapsed_after_first", ToJson(r.mode_fraction_collapsed_after_first)}});
  }
  summary["grids"] = grid_rows;

  // The plots (a plot without a plottable point is left out and noted).
  nlohmann::json plots = nlohmann::json::array();
  const auto plot = [&](const std::string& name, const std::vector<PlotSeries>& series,
                        const PlotOptions& plot_options) {
    Status ok = WritePlotPng(options.out_dir + "/" + name, series, plot_options);
    if (ok.ok())
      plots.push_back(name);
    else if (progress)
      progress(StudyProgress{runs, runs, "", steps, steps, name + ": " + ok.error().message});
  };
  if (!cells.empty()) {
    PlotOptions time_options;
    time_options.title = "Time per update against grid size";
    time_options.x_label = "cells";
    time_options.y_label = "ms per update";
    time_options.log_x = time_options.log_y = true;
    // A slope-1 guide through the first point of the whole-run series.
    std::vector<double> guide;
    for (double c : cells) guide.push_back(per_update.front() * c / cells.front());
    plot("time_vs_cells.png",
         {PlotSeries{"mean over the run", cells, per_update, {}, {}},
          PlotSeries{"updates 2-6 (belief spread)", cells, first_updates, {}, {}},
          PlotSeries{"linear (slope 1)", cells, guide, {}, Rgb{160, 160, 160}}},
         time_options);
    PlotOptions memory_options = time_options;
    memory_options.title = "Memory against grid size";
    memory_options.y_label = "MiB";
    plot("memory_vs_cells.png",
         {PlotSeries{"filter estimate", cells, memory, {}, {}},
          PlotSeries{"peak RSS", cells, peak, {}, {}}},
         memory_options);
  }
  // Accuracy against resolution, one series per angle count.
  std::map<int, std::vector<const ResolutionRow*>> by_angles;
  for (const ResolutionRow& r : rows) {
    if (r.status == "ok") by_angles[r.angles].push_back(&r);
  }
  std::vector<PlotSeries> error_series, fix_series, mode_series;
  for (auto& [angles, list] : by_angles) {
    std::sort(list.begin(), list.end(), [](auto* a, auto* b) { return a->xy_res < b->xy_res; });
    PlotSeries error{std::to_string(angles) + " angles", {}, {}, {}, {}};
    PlotSeries fix = error, mode = error;
    for (const ResolutionRow* r : list) {
      error.x.push_back(r->xy_res);
      error.y.push_back(r->median_error_xy_m.value_or(std::nan("")));
      fix.x.push_back(r->xy_res);
      fix.y.push_back(r->first_within_step ? *r->first_within_step : std::nan(""));
      mode.x.push_back(r->xy_res);
      mode.y.push_back(r->mode_first_collapsed_step ? *r->mode_first_collapsed_step : std::nan(""));
    }
    error_series.push_back(error);
    fix_series.push_back(fix);
    mode_series.push_back(mode);
  }
  const bool has_truth = std::any_of(rows.begin(), rows.end(), [](const ResolutionRow& r) {
    return r.median_error_xy_m.has_value();
  });
  if (!by_angles.empty()) {
    PlotOptions accuracy;
    accuracy.x_label = "xy resolution (m)";
    if (has_truth) {
      accuracy.title = "Median position error (from the first fix on)";
      accuracy.y_label = "median error (m)";
      plot("accuracy_vs_resolution.png", error_series, accuracy);
      accuracy.title = "First update within tolerance";
      accuracy.y_label = "update";
      plot("first_fix_vs_resolution.png", fix_series, accuracy);
    } else {
      accuracy.title = "First update with the belief in one mode (no truth)";
      accuracy.y_label = "update";
      plot("accuracy_vs_resolution.png", mode_series, accuracy);
    }
  }
  summary["plots"] = plots;
  written = WriteTextFileAtomically(options.out_dir + "/summary.json", summary.dump(2) + "\n");
  if (!written.ok()) return written.error();
  return summary;
}

Result<nlohmann::json> RunActiveSensingStudy(const ActiveSensingStudyOptions& options,
                                             const StudyProgressCallback& progress) {
  Status dir = MakeDirectory(options.out_dir);
  if (!dir.ok()) return dir.error();
  if (options.readings <= 0) return MakeError("", 0, "--readings", "must be positive");
  Result<int> scans =
      CountLogScans(options.base.log_path, options.base.log_format, options.base.sensor);
  if (!scans.ok()) return scans.error();
  std::vector<int> starts = options.start_scans;
  if (starts.empty()) {
    const int runs = std::max(1, options.runs);
    const int room = std::max(0, scans.value() - options.readings);
    for (int r = 0; r < runs; ++r) starts.push_back(runs == 1 ? 0 : room * r / (runs - 1));
  }
  for (int start : starts) {
    if (start < 0 || start >= scans.value()) {
      return MakeError(options.base.log_path, 0, "--starts",
                       "start scan " + std::to_string(start) + " outside the log's " +
                           std::to_string(scans.value()) + " scans");
    }
  }
  const int runs = static_cast<int>(starts.size());
  const std::vector<std::pair<std::string, SensingPolicy>> policies{
      {"entropy", SensingPolicy::kEntropy}, {"random", SensingPolicy::kRandom}};
  const int length = options.readings;
  std::string csv = "policy,run,start_scan,reading,entropy,error_xy_m,sensor_readings_used\n";
  nlohmann::json summary;
  summary["map"] = options.base.map_path;
  summary["log"] = options.base.log_path;
  summary["readings"] = length;
  summary["start_scans"] = starts;
  summary["grid"] = {{"xy_res", options.base.xy_res}, {"angles", options.base.angles}};
  summary["tolerance"] = {{"xy_m", options.base.tolerance.xy_m},
                          {"theta_deg", options.base.tolerance.theta_deg}};
  std::map<std::string,
           std::pair<std::vector<std::vector<double>>, std::vector<std::vector<double>>>>
      curves;
  const std::string slice_path = options.out_dir + "/.slice.log";
  for (int r = 0; r < runs; ++r) {
    Status sliced =
        WriteLogSlice(options.base.log_path, options.base.sensor, starts[r], length, slice_path);
    if (!sliced.ok()) return sliced.error();
    for (std::size_t p = 0; p < policies.size(); ++p) {
      const std::string& name = policies[p].first;
      LocalizeOptions run = options.base;
      run.log_path = slice_path;
      run.sensing = policies[p].second;
      run.seed = options.base.seed + r;
      run.max_steps = length;
      run.poses_csv.clear();
      run.summary_json.clear();
      run.belief_out.clear();
      run.png_dir.clear();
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
      Result<nlohmann::json> result = RunLocalize(run, on_step);
      if (!result.ok()) {
        std::remove(slice_path.c_str());
        return result.error();
      }
      const nlohmann::json& s = result.value();
      summary[name]["runs"].push_back({{"start_scan", starts[r]},
                                       {"steps", s["steps"]},
                                       {"first_within_step", s["first_within_step"]},
                                       {"converged_step", s["converged_step"]},
                                       {"final_entropy", s["final"]["entropy"]},
                                       {"error_final", s["error_final"]}});
      for (int i = 0; i < length; ++i) {
        char row[160];
        std::snprintf(row, sizeof(row), "%s,%d,%d,%d,", name.c_str(), r + 1, starts[r], i + 1);
        csv += row;
        csv += std::isfinite(entropy[i]) ? Csv(std::optional<double>(entropy[i]), "%.6f") : "";
        csv += ",";
        csv += std::isfinite(error[i]) ? Csv(std::optional<double>(error[i]), "%.4f") : "";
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
    const Curve entropy = MeanCurve(curves[name].first, length);
    const Curve error = MeanCurve(curves[name].second, length);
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
  return summary;
}

}  // namespace amloc
