#include "engine/app/resolution_assembly.h"

#include "engine/app/json_file.h"
#include "engine/app/resolution_report.h"
#include "engine/app/shard.h"
#include "engine/io/atomic_file.h"

namespace amloc {
namespace {

using Json = nlohmann::json;

// Returns the row that ResolutionRowJson wrote as `j`; an error names `path` and the field.
Result<ResolutionRow> RowOf(const Json& j, const std::string& path) {
  ResolutionRow r;
  std::string status;
  std::optional<double> per_update_ms, model_s, total_s, x, y, theta;
  Json final_pose;
  for (const Status& s :
       {ReadField(j, "xy_res_m", path, r.xy_res),
        ReadField(j, "angles", path, r.angles),
        ReadField(j, "nx", path, r.nx),
        ReadField(j, "ny", path, r.ny),
        ReadField(j, "cells", path, r.cells),
        ReadField(j, "status", path, status),
        ReadField(j, "representation", path, r.representation),
        ReadField(j, "note", path, r.note),
        ReadField(j, "memory_mb", path, r.memory_mb),
        ReadOptionalField(j, "peak_rss_mb", path, r.peak_rss_mb),
        ReadOptionalField(j, "per_update_ms", path, per_update_ms),
        ReadOptionalField(j, "first_updates_ms", path, r.first_updates_ms),
        ReadOptionalField(j, "model_s", path, model_s),
        ReadOptionalField(j, "total_s", path, total_s),
        ReadField(j, "steps", path, r.steps),
        ReadOptionalField(j, "first_within_step", path, r.metrics.first_within_step),
        ReadOptionalField(j, "converged_step", path, r.metrics.converged_step),
        ReadOptionalField(j, "fraction_within_after_first", path,
                          r.metrics.fraction_within_after_first),
        ReadOptionalField(j, "median_error_xy_m", path, r.metrics.median_error_xy_m),
        ReadOptionalField(j, "mode_first_collapsed_step", path, r.mode.first_collapsed_step),
        ReadOptionalField(j, "mode_fraction_collapsed_after_first", path,
                          r.mode.fraction_collapsed_after_first),
        ReadField(j, "final", path, final_pose),
        ReadOptionalField(final_pose, "x_m", path, x),
        ReadOptionalField(final_pose, "y_m", path, y),
        ReadOptionalField(final_pose, "theta_rad", path, theta)}) {
    if (!s.ok()) return s.error();
  }
  if (status != "ok" && status != "refused") {
    return MakeError(path, 0, "status", "expected \"ok\" or \"refused\", got \"" + status + "\"");
  }
  r.refused = status == "refused";
  // A grid that ran has its timing and its last estimate whole; a refused one has neither.
  if (per_update_ms && model_s && total_s) {
    r.timing = LocalizeSummary::Timing{*total_s, *model_s, *per_update_ms};
  } else if (per_update_ms || model_s || total_s) {
    return MakeError(path, 0, "per_update_ms", "timing given in part");
  }
  if (x && y && theta) {
    r.final_pose = Pose2{*x, *y, *theta};
  } else if (x || y || theta) {
    return MakeError(path, 0, "final", "estimate given in part");
  }
  return r;
}

// Reads the record of grid `grid` from `dir`.
Result<ResolutionRow> ReadResolutionRecord(const std::string& dir, int grid) {
  const std::string path = dir + "/" + RunRecordName(grid);
  Result<Json> read = ReadJsonFile(path);
  if (!read.ok()) return read.error();
  int run = 0;
  Json row;
  for (const Status& s :
       {ReadField(read.value(), "run", path, run), ReadField(read.value(), "row", path, row)}) {
    if (!s.ok()) return s.error();
  }
  if (run != grid) return MakeError(path, 0, "run", "is not " + std::to_string(grid));
  return RowOf(row, path);
}

}  // namespace

Status WriteResolutionRecord(const std::string& dir, int grid, const ResolutionRow& row) {
  const Json j = {{"run", grid}, {"row", ResolutionRowJson(row)}};
  return WriteTextFileAtomically(dir + "/" + RunRecordName(grid), j.dump(2) + "\n");
}

Result<ResolutionStudyResult> AssembleResolutionStudy(
    const std::string& dir, int grids, const Json& settings, FigureFormat format,
    const std::function<void(const std::string&)>& warn) {
  ResolutionStudyResult result;
  Status read = ReadField(settings, "updates_per_grid", "settings", result.updates_per_grid);
  if (!read.ok()) return read.error();
  for (int grid = 1; grid <= grids; ++grid) {
    Result<ResolutionRow> row = ReadResolutionRecord(dir, grid);
    if (!row.ok()) return row.error();
    result.rows.push_back(std::move(row).value());
  }
  Status written = WriteResolutionCsv(dir + "/resolutions.csv", result.rows);
  if (!written.ok()) return written.error();
  result.fits = FitResolutionRows(result.rows);
  Json& summary = result.summary;
  summary = settings;
  summary["fit"] = ResolutionFitsJson(result.fits);
  summary["grids"] = ResolutionRowsJson(result.rows);
  summary["plots"] = WriteResolutionPlots(dir, result.rows, format, warn);
  written = WriteTextFileAtomically(dir + "/summary.json", summary.dump(2) + "\n");
  if (!written.ok()) return written.error();
  return result;
}

}  // namespace amloc
