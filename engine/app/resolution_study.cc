#include "engine/app/resolution_study.h"

#include <algorithm>
#include <cstdio>
#include <functional>
#include <memory>
#include <vector>

#include "engine/app/resolution_assembly.h"
#include "engine/app/shard_recorder.h"
#include "engine/common/stopwatch.h"
#include "engine/io/directory.h"
#include "engine/log/scan_reader.h"
#include "engine/world/memory_budget.h"

namespace amloc {
namespace {

std::string GridLabel(double xy_res, int angles) {
  char text[64];
  std::snprintf(text, sizeof(text), "%g m x %d", xy_res, angles);
  return text;
}

// Returns the rows of every grid of the study with its size and memory; a grid
// that cannot be built or would not fit is marked refused. Smallest first.
std::vector<ResolutionRow> PlanGrids(const ResolutionStudyOptions& options,
                                     std::shared_ptr<const OccupancyMap> map,
                                     const SensorRig& rig) {
  std::vector<ResolutionRow> rows;
  for (double res : options.xy_res) {
    for (int angles : options.angles) {
      ResolutionRow row;
      row.xy_res = res;
      row.angles = angles;
      WorldOptions world = options.base.world;
      world.xy_res = res;
      world.angles = angles;
      Result<std::shared_ptr<const GridMap>> grid = BuildWorldGrid(map, world);
      if (!grid.ok()) {
        row.refused = true;
        row.note = grid.error().Message();
      } else {
        const GridGeometry& g = grid.value()->geometry;
        row.nx = g.nx();
        row.ny = g.ny();
        row.cells = static_cast<double>(g.cells());
        const std::uint64_t needed = WorldMemoryBytes(g, rig);
        row.memory_mb = needed / 1048576.0;
        // A grid the dense filter cannot hold may still run adaptive (the run decides).
        Status fits = world.representation == Representation::kDense
                          ? CheckMemory(g, needed, WorldMemoryLimit(world))
                          : Status();
        if (!fits.ok()) {
          row.refused = true;
          row.note = fits.error().Message();
        }
      }
      rows.push_back(std::move(row));
    }
  }
  std::stable_sort(rows.begin(), rows.end(), [](const ResolutionRow& a, const ResolutionRow& b) {
    return a.cells < b.cells;
  });
  return rows;
}

// Fills `row` from the summary of its grid's run.
void RecordRun(const LocalizeSummary& s, ResolutionRow& row) {
  row.steps = s.steps;
  row.representation = s.representation.name;
  row.timing = s.timing;
  row.metrics = s.metrics;
  row.mode = s.mode;
  row.final_pose = s.final_pose;
}

// Runs global localization on `row`'s grid (`steps` updates, under the memory
// `limit`) and fills the row with what it found and measured, or marks it refused
// when the run is refused for memory; `tell` hears each update and warning.
Status RunGrid(const LocalizeOptions& base, std::uint64_t limit,
               const std::function<void(int step, const std::string& message)>& tell,
               ResolutionRow& row) {
  LocalizeOptions run = base;
  run.world.xy_res = row.xy_res;
  run.world.angles = row.angles;
  run.world.memory_limit_bytes = limit;
  run.outputs = LocalizeOutputs();
  // Updates 2–6 are timed from the progress events: the belief is still spread.
  std::vector<double> step_times;
  const Stopwatch run_time;
  const ProgressCallback on_step = [&](const LocalizeProgress& p) {
    if (p.stage == LocalizeProgress::Stage::kStep) {
      if (p.step <= 6) step_times.push_back(run_time.Seconds());
      tell(p.step, "");
    } else if (p.stage == LocalizeProgress::Stage::kWarning) {
      tell(p.step, p.message);
    }
  };
  ResetPeakResident();
  const std::uint64_t rss_before = PeakResidentSinceReset();
  Result<LocalizeSummary> summary = RunLocalize(run, on_step);
  if (!summary.ok()) {
    if (summary.error().code != ErrorCode::kRefusedMemory) return summary.error();
    row.refused = true;
    row.note = summary.error().Message();
    return Status();
  }
  const std::uint64_t peak = PeakResidentSinceReset();
  row.peak_rss_mb = peak > 0 && rss_before > 0 ? peak / 1048576.0 : summary.value().peak_rss_mb;
  RecordRun(summary.value(), row);
  if (step_times.size() >= 2) {
    row.first_updates_ms =
        1000.0 * (step_times.back() - step_times.front()) / (step_times.size() - 1);
  }
  return Status();
}

}  // namespace

Result<ResolutionStudyResult> RunResolutionStudy(const ResolutionStudyOptions& options,
                                                 const StudyProgressCallback& progress) {
  Status dir = EnsureDirectory(options.out_dir, "out_dir");
  if (!dir.ok()) return dir.error();
  if (options.xy_res.empty() || options.angles.empty()) {
    return MakeError("", 0, "xy_res", "no grid to study");
  }
  const LogInput& input = options.base.input;
  Result<std::shared_ptr<const OccupancyMap>> map = LoadWorldMap(options.base.world);
  if (!map.ok()) return map.error();
  Result<SensorRig> rig = RigOfLog(options.base.world, input.log_path, input.log_format);
  if (!rig.ok()) return rig.error();
  Result<int> scans = CountLogScans(input.log_path, input.log_format, options.base.world.sensor);
  if (!scans.ok()) return scans.error();
  const int steps = input.max_steps > 0 ? std::min(input.max_steps, scans.value()) : scans.value();
  const std::uint64_t limit = WorldMemoryLimit(options.base.world);

  std::vector<ResolutionRow> rows = PlanGrids(options, map.value(), rig.value());
  const int runs = static_cast<int>(rows.size());
  Result<ShardRecorder> shard =
      ShardRecorder::Begin(options.shard, options.out_dir, options.base.world.map_path,
                           options.base.seed, runs, "grids ({xy_res} x {angles})");
  if (!shard.ok()) return shard.error();
  for (int grid : shard.value().runs()) {
    ResolutionRow& row = rows[grid - 1];
    const std::string label = GridLabel(row.xy_res, row.angles);
    const auto tell = [&](int step, const std::string& message) {
      if (progress) progress(StudyProgress{grid, runs, label, step, steps, message});
    };
    if (!row.refused) {
      Status ran = RunGrid(options.base, limit, tell, row);
      if (!ran.ok()) return ran.error();
    }
    if (row.refused) tell(steps, "refused: " + row.note);
    Status written = WriteResolutionRecord(options.out_dir, grid, row);
    if (!written.ok()) return written.error();
    shard.value().AddFile(RunRecordName(grid));
  }

  const nlohmann::json settings = {{"map", options.base.world.map_path},
                                   {"log", input.log_path},
                                   {"sensor", SensorKindName(options.base.world.sensor)},
                                   {"beams", rig.value().beams.size()},
                                   {"updates_per_grid", steps},
                                   {"memory_limit_gb", limit / 1073741824.0}};
  if (shard.value().sharded()) {
    Status finished = shard.value().Finish(settings);
    if (!finished.ok()) return finished.error();
    ResolutionStudyResult result;
    result.updates_per_grid = steps;
    result.summary = settings;
    return result;
  }
  return AssembleResolutionStudy(options.out_dir, runs, settings, options.figure_format,
                                 [&](const std::string& message) {
                                   if (progress) {
                                     progress(StudyProgress{runs, runs, "", steps, steps, message});
                                   }
                                 });
}

}  // namespace amloc
