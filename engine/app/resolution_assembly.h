// The outputs of `amloc study resolutions` assembled from per-grid records: an
// unsharded study and `merge` both write them through this code, so a merged
// sharded study is the unsharded one byte for byte but for what each grid
// measured of its machine (times and peak RSS, kept per grid as it ran).
#ifndef AMLOC_ENGINE_APP_RESOLUTION_ASSEMBLY_H_
#define AMLOC_ENGINE_APP_RESOLUTION_ASSEMBLY_H_

#include <functional>
#include <nlohmann/json.hpp>
#include <string>

#include "engine/app/resolution_study.h"
#include "engine/common/status.h"
#include "engine/io/figure.h"

namespace amloc {

// Writes grid `grid` (1-based, in the study's order: smallest first) to
// `dir`/RunRecordName(grid): its row as summary.json's `grids` holds it, exact.
Status WriteResolutionRecord(const std::string& dir, int grid, const ResolutionRow& row);

// Reads the records of grids 1..`grids` in `dir` and writes there resolutions.csv,
// the plots (as `format`) and summary.json: `settings` (which hold
// `updates_per_grid`) with the fits, the grids and the plots written. A plot that
// cannot be drawn is told to `warn`. Returns the rows and fits; an error names
// the record at fault.
Result<ResolutionStudyResult> AssembleResolutionStudy(
    const std::string& dir, int grids, const nlohmann::json& settings, FigureFormat format,
    const std::function<void(const std::string&)>& warn);

}  // namespace amloc

#endif  // AMLOC_ENGINE_APP_RESOLUTION_ASSEMBLY_H_
