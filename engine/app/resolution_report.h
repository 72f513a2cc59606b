// What the resolution study writes: resolutions.csv, the rows and fits of its
// summary.json, and the time, memory and accuracy plots.
#ifndef AMLOC_ENGINE_APP_RESOLUTION_REPORT_H_
#define AMLOC_ENGINE_APP_RESOLUTION_REPORT_H_

#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "engine/app/resolution_study.h"
#include "engine/common/status.h"
#include "engine/io/figure.h"

namespace amloc {

// Writes the rows to `path` as resolutions.csv (one row per grid, notes quoted).
Status WriteResolutionCsv(const std::string& path, const std::vector<ResolutionRow>& rows);

// Returns the row as an entry of the summary's `grids`: every figure of the row's
// outputs, exact (what a grid's record holds).
nlohmann::json ResolutionRowJson(const ResolutionRow& row);

// Returns the rows as the summary's `grids` array.
nlohmann::json ResolutionRowsJson(const std::vector<ResolutionRow>& rows);

// Returns the log–log slopes of time and memory against cells over the grids that ran.
ResolutionFits FitResolutionRows(const std::vector<ResolutionRow>& rows);

// Returns the fits as the summary's `fit` object.
nlohmann::json ResolutionFitsJson(const ResolutionFits& fits);

// Writes time_vs_cells, memory_vs_cells and accuracy_vs_resolution (with
// first_fix_vs_resolution where the log has truth) into `out_dir` as `format`;
// returns the file names written. A plot that cannot be drawn is told to `warn`.
nlohmann::json WriteResolutionPlots(const std::string& out_dir,
                                    const std::vector<ResolutionRow>& rows, FigureFormat format,
                                    const std::function<void(const std::string&)>& warn);

}  // namespace amloc

#endif  // AMLOC_ENGINE_APP_RESOLUTION_REPORT_H_
