#include "engine/app/entropy_run.h"

#include <cmath>
#include <cstdio>
#include <memory>
#include <numeric>
#include <optional>
#include <string>
#include <vector>

#include "engine/app/belief_model.h"
#include "engine/app/localize_filter.h"
#include "engine/io/atomic_file.h"
#include "engine/io/belief_io.h"
#include "engine/io/sparse_belief_io.h"

namespace amloc {
nlohmann::json EntropyReportJson(const EntropyReport& report) {
  nlohmann::json sensors = nlohmann::json::array();
  for (std::size_t i = 0; i < report.sensors.size(); ++i) {
    sensors.push_back(
        {{"index", report.sensors[i]}, {"expected_entropy", report.expected_entropy[i]}});
  }
  nlohmann::json json = {{"method", EntropyMethodName(report.method)},
                         {"prior_entropy", report.prior_entropy},
                         {"sensors", sensors},
                         {"best", report.best},
                         {"time_ms", report.time_ms},
                         {"backend", report.ran_on}};
  if (report.gaussian) {
    json["gaussian"] = {{"cells", report.gaussian->cells},
                        {"coverage", report.gaussian->coverage},
                        {"shape_gap_nats", report.gaussian->shape_gap},
                        {"expected_entropy", report.gaussian->expected_entropy}};
  }
  if (!report.fallback.empty()) json["fell_back_to_exact"] = report.fallback;
  if (report.validation) {
    const EntropyValidation& v = *report.validation;
    json["validation"] = {{"reference", "exhaustive"},
                          {"exhaustive", v.exhaustive},
                          {"max_abs_deviation", v.max_abs_deviation},
                          {"max_rel_deviation", v.max_rel_deviation},
                          {"exhaustive_best", v.exhaustive_best},
                          {"best_agrees", v.best_agrees},
                          {"exhaustive_ms", v.exhaustive_ms}};
  }
  return json;
}

namespace {

// The belief `amloc entropy` reads: a dense file, or an adaptive run's sparse one.
struct EntropyInput {
  std::optional<LoadedBelief> dense;
  std::optional<LoadedSparseBelief> sparse;

  const GridGeometry& geometry() const {
    return dense ? dense->belief.geometry() : sparse->belief.geometry;
  }
  const BeliefMetadata& metadata() const { return dense ? dense->metadata : sparse->metadata; }
};

Result<EntropyInput> ReadEntropyInput(const std::string& path) {
  Result<bool> sparse = IsSparseBeliefFile(path);
  if (!sparse.ok()) return sparse.error();
  EntropyInput input;
  if (sparse.value()) {
    Result<LoadedSparseBelief> loaded = LoadSparseBelief(path);
    if (!loaded.ok()) return loaded.error();
    input.sparse = std::move(loaded).value();
  } else {
    Result<LoadedBelief> loaded = LoadBelief(path);
    if (!loaded.ok()) return loaded.error();
    input.dense = std::move(loaded).value();
  }
  return input;
}

// The exact method on the tiles of a sparse belief plus its aggregate, and with
// `validate` the exhaustive sum on the dense array it stands for (where it fits).
Result<EntropyReport> SparseEntropy(const SparseBeliefData& belief, const std::string& path,
                                    std::shared_ptr<const GridMap> grid, const SensorRig& rig,
                                    WorldOptions world_options, const EntropyRequest& request,
                                    const std::optional<RecordedModel>& recorded,
                                    const BackendWarning& warn) {
  if (request.method != EntropyMethod::kExact) {
    return MakeError(path, 0, "method",
                     "a sparse belief (an adaptive run's) is ranked by the exact method; "
                     "{validate} compares it with the exhaustive sum where its grid fits");
  }
  world_options.representation = Representation::kAdaptive;
  Result<LocalizeFilter> run = BuildLocalizeFilter(grid, rig, world_options, {}, warn);
  if (!run.ok()) return run.error();
  const SensorModel& model = *run.value().world.model;
  if (recorded) {
    Status same = CheckSameModel(*recorded, model, BeliefSidecarPath(path));
    if (!same.ok()) return same.error();
  }
  AdaptiveFilter& filter = *run.value().adaptive;
  Status loaded = filter.LoadSparse(belief, path);
  if (!loaded.ok()) return loaded.error();
  std::vector<int> sensors = request.sensors;
  if (sensors.empty()) {
    sensors.resize(model.rig.beams.size());
    std::iota(sensors.begin(), sensors.end(), 0);
  }
  EntropyReport report = ComputeExpectedEntropiesByHistograms(filter, model.likelihood, sensors);
  report.ran_on = "the tiles and aggregate of the sparse belief on the cpu";
  if (!request.validate) return report;
  Result<const Belief*> dense = filter.DenseBelief();
  if (!dense.ok()) {
    Error e = dense.error();
    e.field = "validate";
    return e;
  }
  // Where the coarse level is the fine grid its filter holds the fine tables
  // already; elsewhere they are cast for the reference.
  const CoarseLevel& level = run.value().level;
  MarkovFilter* reference = &filter.coarse();
  std::optional<World> world;
  std::unique_ptr<MarkovFilter> own;
  if (level.xy_factor > 1 || level.angle_factor > 1) {
    world_options.representation = Representation::kDense;
    Result<World> built = BuildWorld(grid, rig, world_options);
    if (!built.ok()) return built.error();
    world = std::move(built).value();
    own = MakeFilter(*world, world_options, warn);
    reference = own.get();
  }
  const Belief assembled = *dense.value();  // a copy: it may be the coarse level's own
  reference->backend().SetBelief(assembled);
  EntropyRequest exhaustive;
  exhaustive.method = EntropyMethod::kExhaustive;
  exhaustive.sensors = sensors;
  const EntropyReport sum = ComputeExpectedEntropies(reference->backend(), reference->grid_map(),
                                                     reference->model(), exhaustive);
  report.validation = CompareWithExhaustive(report, sum.expected_entropy, sum.time_ms);
  return report;
}

}  // namespace

Result<EntropyRunResult> RunEntropy(const EntropyOptions& options) {
  Result<EntropyInput> input = ReadEntropyInput(options.belief_path);
  if (!input.ok()) return input.error();
  const GridGeometry& bg = input.value().geometry();
  const std::string sidecar = BeliefSidecarPath(options.belief_path);
  if (options.grid_given && (!(std::fabs(options.world.xy_res - bg.xy_res()) <= 1e-9) ||
                             options.world.angles != bg.ntheta())) {
    char grid[96];
    std::snprintf(grid, sizeof(grid), "%.4g m x %d angles", bg.xy_res(), bg.ntheta());
    return MakeError(sidecar, 0, options.world.angles != bg.ntheta() ? "angles" : "xy_res",
                     std::string("the belief's grid is ") + grid +
                         "; leave {xy_res} and {angles} out to use it");
  }
  Result<std::optional<RecordedModel>> recorded =
      ReadRecordedModel(input.value().metadata().extra, sidecar);
  if (!recorded.ok()) return recorded.error();
  WorldOptions world_options = options.world;
  if (recorded.value()) {
    // What the user left open comes from the record; the rest is checked below.
    const RecordedModel& r = *recorded.value();
    if (options.from_belief.sensor) world_options.sensor = r.sensor;
    if (options.from_belief.beams) world_options.laser.beams = r.beams;
    if (options.from_belief.ranges) {
      world_options.laser.max_range = world_options.sonar.max_range = r.max_range_m;
      world_options.laser.bin_width = world_options.sonar.bin_width = r.bin_width_m;
    }
    if (options.from_belief.beam_model) world_options.beam_model = r.beam_model;
  }
  world_options.xy_res = bg.xy_res();
  world_options.angles = bg.ntheta();
  if (input.value().sparse) world_options.representation = Representation::kAdaptive;
  Result<std::shared_ptr<const OccupancyMap>> map = LoadWorldMap(world_options);
  if (!map.ok()) return map.error();
  Result<std::shared_ptr<const GridMap>> grid = BuildWorldGrid(map.value(), world_options);
  if (!grid.ok()) return grid.error();
  const GridGeometry& g = grid.value()->geometry;
  if (g.nx() != bg.nx() || g.ny() != bg.ny() || std::fabs(g.origin_x() - bg.origin_x()) > 1e-6 ||
      std::fabs(g.origin_y() - bg.origin_y()) > 1e-6) {
    return MakeError(options.belief_path, 0, "shape",
                     "belief grid " + std::to_string(bg.nx()) + " x " + std::to_string(bg.ny()) +
                         " does not match the map's grid " + std::to_string(g.nx()) + " x " +
                         std::to_string(g.ny()) + " at " + std::to_string(bg.xy_res()) + " m");
  }
  Result<SensorRig> rig = RigOfOptions(world_options, options.log_path);
  if (!rig.ok()) return rig.error();
  EntropyRunResult result;
  const BackendWarning warn = [&result](const std::string& message) {
    result.warnings.push_back(message);
  };
  result.sensor = SensorKindName(rig.value().kind);
  if (input.value().sparse) {
    Result<EntropyReport> report =
        SparseEntropy(input.value().sparse->belief, options.belief_path, grid.value(), rig.value(),
                      world_options, options.request, recorded.value(), warn);
    if (!report.ok()) return report.error();
    result.report = std::move(report).value();
  } else {
    Result<World> world = BuildWorld(grid.value(), rig.value(), world_options);
    if (!world.ok()) return world.error();
    const SensorModel& model = *world.value().model;
    if (recorded.value()) {
      Status same = CheckSameModel(*recorded.value(), model, sidecar);
      if (!same.ok()) return same.error();
    }
    std::unique_ptr<MarkovFilter> filter = MakeFilter(world.value(), world_options, warn);
    ComputeBackend& backend = filter->backend();
    backend.SetBelief(input.value().dense->belief);
    if (backend.Normalize() <= 0) {
      return MakeError(options.belief_path, 0, "data", "belief holds no mass");
    }
    result.report = ComputeExpectedEntropies(backend, *grid.value(), model, options.request);
  }
  if (!options.json_path.empty()) {
    Status written =
        WriteTextFileAtomically(options.json_path, result.ToJson(options).dump(2) + "\n");
    if (!written.ok()) return written.error();
  }
  return result;
}

nlohmann::json EntropyRunResult::ToJson(const EntropyOptions& options) const {
  nlohmann::json json = EntropyReportJson(report);
  json["sensor"] = sensor;
  json["belief"] = options.belief_path;
  json["map"] = options.world.map_path;
  if (!warnings.empty()) {
    std::string joined;
    for (const std::string& w : warnings) joined += (joined.empty() ? "" : "; ") + w;
    json["warning"] = joined;
  }
  return json;
}

}  // namespace amloc
