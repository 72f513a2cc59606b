#include "engine/app/resolution_report.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>

#include "engine/eval/statistics.h"
#include "engine/io/atomic_file.h"
#include "engine/io/json_optional.h"
#include "engine/io/plot.h"

namespace amloc {
namespace {

std::string Csv(const std::optional<double>& v, const char* format = "%.6g") {
  if (!v) return "";
  char text[48];
  std::snprintf(text, sizeof(text), format, *v);
  return text;
}
std::string Csv(const std::optional<int>& v) { return v ? std::to_string(*v) : ""; }

// Returns the `field` of the row's run timing, absent where the grid was refused.
std::optional<double> TimingOf(const ResolutionRow& r, double LocalizeSummary::Timing::*field) {
  return r.timing ? std::optional<double>((*r.timing).*field) : std::nullopt;
}

// Returns the `field` of the row's final estimate, absent where the grid was refused.
std::optional<double> FinalOf(const ResolutionRow& r, double Pose2::*field) {
  return r.final_pose ? std::optional<double>((*r.final_pose).*field) : std::nullopt;
}

// The columns of the rows that ran, as the fits and the plots use them.
struct RunColumns {
  std::vector<double> cells, per_update, first_updates, memory, peak;
};

RunColumns ColumnsOf(const std::vector<ResolutionRow>& rows) {
  RunColumns c;
  for (const ResolutionRow& r : rows) {
    if (r.refused) continue;
    c.cells.push_back(r.cells);
    c.per_update.push_back(r.per_update_ms().value_or(std::nan("")));
    c.first_updates.push_back(r.first_updates_ms.value_or(std::nan("")));
    c.memory.push_back(r.memory_mb);
    c.peak.push_back(r.peak_rss_mb.value_or(std::nan("")));
  }
  return c;
}

}  // namespace

Status WriteResolutionCsv(const std::string& path, const std::vector<ResolutionRow>& rows) {
  std::string csv =
      "xy_res_m,angles,nx,ny,cells,status,representation,memory_mb,peak_rss_mb,per_update_ms,first_"
      "updates_ms,model_"
      "s,"
      "total_s,steps,first_within_step,converged_step,fraction_within_after_first,median_error_xy_"
      "m,"
      "mode_first_collapsed_step,mode_fraction_collapsed_after_first,final_x_m,final_y_m,final_"
      "theta_rad,"
      "note\n";
  for (const ResolutionRow& r : rows) {
    const LocalizationMetrics& m = r.metrics;
    std::string note = r.note;
    std::replace(note.begin(), note.end(), '"', '\'');
    csv += Csv(std::optional<double>(r.xy_res)) + "," + std::to_string(r.angles) + "," +
           std::to_string(r.nx) + "," + std::to_string(r.ny) + "," +
           Csv(std::optional<double>(r.cells), "%.0f") + "," + r.status() + "," + r.representation +
           "," + Csv(std::optional<double>(r.memory_mb), "%.1f") + "," +
           Csv(r.peak_rss_mb, "%.1f") + "," + Csv(r.per_update_ms(), "%.3f") + "," +
           Csv(r.first_updates_ms, "%.3f") + "," +
           Csv(TimingOf(r, &LocalizeSummary::Timing::model_s), "%.3f") + "," +
           Csv(TimingOf(r, &LocalizeSummary::Timing::total_s), "%.3f") + "," +
           std::to_string(r.steps) + "," + Csv(m.first_within_step) + "," + Csv(m.converged_step) +
           "," + Csv(m.fraction_within_after_first, "%.4f") + "," +
           Csv(m.median_error_xy_m, "%.4f") + "," + Csv(r.mode.first_collapsed_step) + "," +
           Csv(r.mode.fraction_collapsed_after_first, "%.4f") + "," +
           Csv(FinalOf(r, &Pose2::x), "%.3f") + "," + Csv(FinalOf(r, &Pose2::y), "%.3f") + "," +
           Csv(FinalOf(r, &Pose2::theta), "%.4f") + ",\"" + note + "\"\n";
  }
  return WriteTextFileAtomically(path, csv);
}

nlohmann::json ResolutionRowJson(const ResolutionRow& r) {
  return {{"xy_res_m", r.xy_res},
          {"angles", r.angles},
          {"nx", r.nx},
          {"ny", r.ny},
          {"cells", r.cells},
          {"status", r.status()},
          {"representation", r.representation},
          {"note", r.note},
          {"memory_mb", r.memory_mb},
          {"peak_rss_mb", OrNull(r.peak_rss_mb)},
          {"per_update_ms", OrNull(r.per_update_ms())},
          {"first_updates_ms", OrNull(r.first_updates_ms)},
          {"model_s", OrNull(TimingOf(r, &LocalizeSummary::Timing::model_s))},
          {"total_s", OrNull(TimingOf(r, &LocalizeSummary::Timing::total_s))},
          {"steps", r.steps},
          {"first_within_step", OrNull(r.metrics.first_within_step)},
          {"converged_step", OrNull(r.metrics.converged_step)},
          {"fraction_within_after_first", OrNull(r.metrics.fraction_within_after_first)},
          {"median_error_xy_m", OrNull(r.metrics.median_error_xy_m)},
          {"final",
           {{"x_m", OrNull(FinalOf(r, &Pose2::x))},
            {"y_m", OrNull(FinalOf(r, &Pose2::y))},
            {"theta_rad", OrNull(FinalOf(r, &Pose2::theta))}}},
          {"mode_first_collapsed_step", OrNull(r.mode.first_collapsed_step)},
          {"mode_fraction_collapsed_after_first", OrNull(r.mode.fraction_collapsed_after_first)}};
}

nlohmann::json ResolutionRowsJson(const std::vector<ResolutionRow>& rows) {
  nlohmann::json grid_rows = nlohmann::json::array();
  for (const ResolutionRow& r : rows) grid_rows.push_back(ResolutionRowJson(r));
  return grid_rows;
}

ResolutionFits FitResolutionRows(const std::vector<ResolutionRow>& rows) {
  const RunColumns c = ColumnsOf(rows);
  return {LogLogSlope(c.cells, c.per_update), LogLogSlope(c.cells, c.first_updates),
          LogLogSlope(c.cells, c.memory), LogLogSlope(c.cells, c.peak)};
}

nlohmann::json ResolutionFitsJson(const ResolutionFits& fits) {
  return {{"per_update_ms_vs_cells_slope", OrNull(fits.per_update_ms)},
          {"first_updates_ms_vs_cells_slope", OrNull(fits.first_updates_ms)},
          {"memory_mb_vs_cells_slope", OrNull(fits.memory_mb)},
          {"peak_rss_mb_vs_cells_slope", OrNull(fits.peak_rss_mb)}};
}

nlohmann::json WriteResolutionPlots(const std::string& out_dir,
                                    const std::vector<ResolutionRow>& rows, FigureFormat format,
                                    const std::function<void(const std::string&)>& warn) {
  const RunColumns columns = ColumnsOf(rows);
  const std::vector<double>& cells = columns.cells;
  const std::vector<double>& per_update = columns.per_update;
  const std::vector<double>& first_updates = columns.first_updates;
  const std::vector<double>& memory = columns.memory;
  const std::vector<double>& peak = columns.peak;
  // A plot without a plottable point is left out and noted.
  nlohmann::json plots = nlohmann::json::array();
  const auto plot = [&](const std::string& stem, const std::vector<PlotSeries>& series,
                        const PlotOptions& plot_options) {
    const std::string name = FigureFileName(stem, format);
    Status ok = WritePlot(out_dir + "/" + name, series, plot_options, format);
    if (ok.ok())
      plots.push_back(name);
    else if (warn)
      warn(name + ": " + ok.error().message);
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
    plot("time_vs_cells",
         {PlotSeries{"mean over the run", cells, per_update, {}, {}},
          PlotSeries{"updates 2-6 (belief spread)", cells, first_updates, {}, {}},
          PlotSeries{"linear (slope 1)", cells, guide, {}, Rgb{120, 120, 120}, true}},
         time_options);
    PlotOptions memory_options = time_options;
    memory_options.title = "Memory against grid size";
    memory_options.y_label = "MiB";
    plot("memory_vs_cells",
         {PlotSeries{"filter estimate", cells, memory, {}, {}},
          PlotSeries{"peak RSS", cells, peak, {}, {}}},
         memory_options);
  }
  // Accuracy against resolution, one series per angle count.
  std::map<int, std::vector<const ResolutionRow*>> by_angles;
  for (const ResolutionRow& r : rows) {
    if (!r.refused) by_angles[r.angles].push_back(&r);
  }
  std::vector<PlotSeries> error_series, fix_series, mode_series;
  for (auto& [angles, list] : by_angles) {
    std::sort(list.begin(), list.end(), [](auto* a, auto* b) { return a->xy_res < b->xy_res; });
    PlotSeries error{std::to_string(angles) + " angles", {}, {}, {}, {}};
    PlotSeries fix = error, mode = error;
    for (const ResolutionRow* r : list) {
      error.x.push_back(r->xy_res);
      error.y.push_back(r->metrics.median_error_xy_m.value_or(std::nan("")));
      fix.x.push_back(r->xy_res);
      fix.y.push_back(r->metrics.first_within_step ? *r->metrics.first_within_step : std::nan(""));
      mode.x.push_back(r->xy_res);
      mode.y.push_back(r->mode.first_collapsed_step ? *r->mode.first_collapsed_step : std::nan(""));
    }
    error_series.push_back(error);
    fix_series.push_back(fix);
    mode_series.push_back(mode);
  }
  const bool has_truth = std::any_of(rows.begin(), rows.end(), [](const ResolutionRow& r) {
    return r.metrics.median_error_xy_m.has_value();
  });
  if (!by_angles.empty()) {
    PlotOptions accuracy;
    accuracy.x_label = "xy resolution (m)";
    if (has_truth) {
      accuracy.title = "Median position error (from the first fix on)";
      accuracy.y_label = "median error (m)";
      plot("accuracy_vs_resolution", error_series, accuracy);
      accuracy.title = "First update within tolerance";
      accuracy.y_label = "update";
      plot("first_fix_vs_resolution", fix_series, accuracy);
    } else {
      accuracy.title = "First update with the belief in one mode (no truth)";
      accuracy.y_label = "update";
      plot("accuracy_vs_resolution", mode_series, accuracy);
    }
  }
  return plots;
}

}  // namespace amloc
