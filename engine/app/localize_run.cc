#include "engine/app/localize_run.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <memory>
#include <optional>
#include <utility>
#include <vector>

#include "engine/app/memory_budget.h"
#include "engine/app/scan_assembler.h"
#include "engine/filter/markov_filter.h"
#include "engine/io/atomic_file.h"
#include "engine/io/belief_io.h"
#include "engine/io/belief_picture.h"
#include "engine/io/png_image.h"
#include "engine/map/map_loader.h"
#include "engine/net/interrupt.h"
#include "engine/net/tcp_link.h"
#include "kernels/belief_kernels.h"

namespace amloc {
namespace {

using Clock = std::chrono::steady_clock;

double SecondsSince(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

// Returns the pose of the frame whose pose in `frame`'s frame is `local`, inverted.
Pose2 Inverse(const Pose2& p) {
  const double c = std::cos(p.theta), s = std::sin(p.theta);
  return {-c * p.x - s * p.y, s * p.x - c * p.y, WrapAngle(-p.theta)};
}

nlohmann::json OptionalNumber(const std::optional<double>& v) {
  return v ? nlohmann::json(*v) : nlohmann::json(nullptr);
}
nlohmann::json OptionalInt(const std::optional<int>& v) {
  return v ? nlohmann::json(*v) : nlohmann::json(nullptr);
}

// Returns the rig for the log's first scan of the chosen kind.
Result<SensorRig> RigForScan(const LocalizeOptions& options, const ScanEvent& scan) {
  if (const auto* laser = std::get_if<LaserRecord>(&scan.source)) {
    return LaserRigFromRecord(*laser, options.laser);
  }
  const auto& sonar = std::get<SonarRecord>(scan.source);
  if (!sonar.sensor_poses.empty()) return SonarRigFromRecord(sonar, options.sonar);
  return MakeSonarRing(options.sonar);
}

// Returns the readings of `scan` in the rig's sensor order (NaN where missing).
std::vector<double> RigReadings(const SensorRig& rig, const ScanEvent& scan) {
  std::vector<double> readings(rig.beams.size(), std::nan(""));
  for (std::size_t k = 0; k < rig.beams.size(); ++k) {
    const std::size_t index = rig.scan_indices.empty() ? k : rig.scan_indices[k];
    if (index < scan.ranges.size()) readings[k] = scan.ranges[index];
  }
  return readings;
}

bool PictureDue(int step, int every) { return step <= 5 || (every > 0 && step % every == 0); }

// The run in progress: its filter, outputs and per-update records.
class LocalizeSession {
 public:
  LocalizeSession(const LocalizeOptions& options, const ProgressCallback& progress)
      : options_(options),
        progress_(progress),
        selector_(options.sensing, options.sensing_method, options.seed) {}

  Status Prepare(std::shared_ptr<GridMap> grid_map, const ScanEvent& first_scan);
  Status Process(const ScanEvent& scan);
  Result<nlohmann::json> Finish(const LogStats& log_stats, int ignored_other_kind,
                                const std::string& stopped_reason = "");

 private:
  void Warn(const std::string& message) {
    if (progress_)
      progress_(LocalizeProgress{LocalizeProgress::Stage::kWarning, step_, 0, 0, {}, message});
  }
  // Writes the belief picture of the current update, with its truth and estimate.
  Status WritePicture();

  const LocalizeOptions& options_;
  const ProgressCallback& progress_;
  std::shared_ptr<const GridMap> grid_map_;
  std::shared_ptr<const SensorModel> model_;
  std::unique_ptr<MarkovFilter> filter_;
  BeamSelector selector_;
  std::ofstream poses_;
  Pose2 previous_odom_;
  int step_ = 0;
  double filter_seconds_ = 0;
  double model_seconds_ = 0;
  ReadingCounts readings_;
  std::vector<StepError> errors_;
  std::vector<double> mode_masses_;
  Pose2 last_world_;
  PoseEstimate last_estimate_;
  std::optional<Pose2> last_truth_grid_;
  double last_entropy_ = 0;
  double last_timestamp_ = 0;
  int timestamps_backwards_ = 0;
  Clock::time_point start_ = Clock::now();
};

Status LocalizeSession::Prepare(std::shared_ptr<GridMap> grid_map, const ScanEvent& first_scan) {
  Result<SensorRig> rig = RigForScan(options_, first_scan);
  if (!rig.ok()) return rig.error();
  const GridGeometry& g = grid_map->geometry;
  const RangeTableSet plan = PlanRangeTables(g, rig.value());
  const std::uint64_t limit =
      options_.memory_limit_bytes > 0 ? options_.memory_limit_bytes : DefaultMemoryLimit();
  Status fits = CheckMemory(
      g, FilterMemoryBytes(g, static_cast<int>(plan.tables.size()), BytesPerBin(plan.binning)),
      limit);
  if (!fits.ok()) return fits;

  if (progress_) {
    progress_(LocalizeProgress{LocalizeProgress::Stage::kModel,
                               0,
                               0,
                               0,
                               {},
                               "casting expected ranges for " + std::to_string(g.cells()) +
                                   " cells, " + std::to_string(plan.tables.size()) + " table(s)"});
  }
  const Clock::time_point model_start = Clock::now();
  model_ =
      std::make_shared<SensorModel>(BuildSensorModel(*grid_map, rig.value(), options_.beam_model));
  model_seconds_ = SecondsSince(model_start);
  grid_map_ = std::move(grid_map);

  BackendRequest request = options_.backend;
  request.warn = [this](const std::string& message) { Warn(message); };
  BackendChoice backend = CreateBackend(request, model_->tables, grid_map_->free);
  if (!backend.warning.empty()) Warn(backend.warning);
  filter_ =
      std::make_unique<MarkovFilter>(grid_map_, model_, std::move(backend.backend), options_.noise);
  if (!options_.prior_belief.empty()) {
    Result<LoadedBelief> prior = LoadBelief(options_.prior_belief);
    if (!prior.ok()) return prior.error();
    const GridGeometry& pg = prior.value().belief.geometry();
    if (pg.nx() != g.nx() || pg.ny() != g.ny() || pg.ntheta() != g.ntheta()) {
      return MakeError(options_.prior_belief, 0, "shape",
                       "prior belief grid differs from the map's grid at this resolution");
    }
    filter_->SetBelief(prior.value().belief);
  }
  previous_odom_ = first_scan.odom;
  if (!options_.poses_csv.empty()) {
    poses_.open(options_.poses_csv);
    if (!poses_) return MakeError(options_.poses_csv, 0, "", "cannot open for writing");
    poses_ << "step,time,x,y,theta,entropy,error_xy_m,error_theta_deg,mode_mass,readings_used,"
              "sensor\n";
  }
  return Status();
}

Status LocalizeSession::WritePicture() {
  BeliefPictureOptions picture;
  picture.truth = last_truth_grid_;
  picture.estimate = last_estimate_.pose;
  Result<RgbImage> image = RenderBeliefPicture(filter_->belief(), *grid_map_, picture);
  if (!image.ok()) return image.error();
  char name[64];
  std::snprintf(name, sizeof(name), "/belief_%05d.png", step_);
  return WritePng(options_.png_dir + name, image.value());
}

Status LocalizeSession::Process(const ScanEvent& scan) {
  ++step_;
  // Motion comes from the odometry poses in line order, not from the clock, so a
  // timestamp that goes back changes nothing here; it is counted and reported.
  if (step_ > 1 && scan.timestamp < last_timestamp_ && timestamps_backwards_++ < 5) {
    char text[160];
    std::snprintf(text, sizeof(text),
                  "update %d: timestamp %.6f is before the previous scan's %.6f (kept; line "
                  "order counts)",
                  step_, scan.timestamp, last_timestamp_);
    Warn(text);
  }
  last_timestamp_ = scan.timestamp;
  const Clock::time_point update_start = Clock::now();
  if (step_ > 1) filter_->Predict(IncrementBetween(previous_odom_, scan.odom));
  if (step_ > 1 && options_.recovery > 0) filter_->MixUniform(options_.recovery);
  previous_odom_ = scan.odom;
  const std::vector<double> readings = RigReadings(model_->rig, scan);
  int sensor = -1;  // every beam
  ReadingCounts counts;
  if (selector_.policy() == SensingPolicy::kAllBeams) {
    counts = filter_->Correct(readings);
  } else {
    // Only beams that returned a reading can be chosen: a no-reading teaches nothing.
    std::vector<int> candidates;
    for (std::size_t k = 0; k < readings.size(); ++k) {
      if (ClassifyReading(readings[k], model_->rig.binning) == ReadingClass::kValid) {
        candidates.push_back(static_cast<int>(k));
      }
    }
    if (!candidates.empty()) {
      sensor = selector_.Choose(*filter_, candidates);
      counts = filter_->CorrectBeam(sensor, readings[sensor]);
    }
  }
  const double entropy = filter_->Entropy();
  const PoseEstimate estimate = filter_->Estimate();
  filter_seconds_ += SecondsSince(update_start);

  readings_.used += counts.used;
  readings_.not_finite += counts.not_finite;
  readings_.non_positive += counts.non_positive;
  readings_.beyond_max += counts.beyond_max;
  // The filter tracks the sensor's frame; report the robot's pose.
  const Pose2 world = Compose(grid_map_->GridToWorld(estimate.pose), Inverse(scan.sensor_mount));
  StepError error;
  if (scan.truth) {
    error.xy_m = PositionDistance(world, *scan.truth);
    error.theta_deg = RadiansToDegrees(HeadingDistance(world, *scan.truth));
  }
  errors_.push_back(error);
  mode_masses_.push_back(estimate.mode_mass);
  last_world_ = world;
  last_entropy_ = entropy;
  if (poses_.is_open()) {
    char row[320];
    std::snprintf(row, sizeof(row), "%d,%.6f,%.4f,%.4f,%.5f,%.6f,", step_, scan.timestamp, world.x,
                  world.y, world.theta, entropy);
    poses_ << row;
    if (error.xy_m) {
      std::snprintf(row, sizeof(row), "%.4f,%.3f", *error.xy_m, *error.theta_deg);
      poses_ << row;
    } else {
      poses_ << ",";
    }
    std::snprintf(row, sizeof(row), ",%.6f,%d,%d\n", estimate.mode_mass, counts.used, sensor);
    poses_ << row << std::flush;
    if (!poses_) return MakeError(options_.poses_csv, 0, "", "write failed");
  }
  last_truth_grid_.reset();
  if (scan.truth)
    last_truth_grid_ = grid_map_->WorldToGrid(Compose(*scan.truth, scan.sensor_mount));
  last_estimate_ = estimate;
  if (!options_.png_dir.empty() && PictureDue(step_, options_.png_every)) {
    Status written = WritePicture();
    if (!written.ok()) return written;
  }
  if (progress_) {
    progress_(LocalizeProgress{LocalizeProgress::Stage::kStep, step_, scan.timestamp, entropy,
                               error.xy_m, ""});
  }
  return Status();
}

Result<nlohmann::json> LocalizeSession::Finish(const LogStats& log_stats, int ignored_other_kind,
                                               const std::string& stopped_reason) {
  const LocalizationMetrics metrics = ComputeMetrics(errors_, options_.tolerance);
  const GridGeometry& g = grid_map_->geometry;
  nlohmann::json summary;
  summary["complete"] = stopped_reason.empty();
  if (!stopped_reason.empty()) summary["stopped"] = stopped_reason;
  summary["steps"] = step_;
  summary["final"] = {{"x", last_world_.x},
                      {"y", last_world_.y},
                      {"theta", last_world_.theta},
                      {"entropy", last_entropy_}};
  summary["first_within_step"] = OptionalInt(metrics.first_within_step);
  summary["fraction_within_after_first"] = OptionalNumber(metrics.fraction_within_after_first);
  summary["converged_step"] = OptionalInt(metrics.converged_step);
  summary["median_error_xy_m"] = OptionalNumber(metrics.median_error_xy_m);
  if (!errors_.empty() && errors_.back().xy_m) {
    summary["error_final"] = {{"xy_m", *errors_.back().xy_m},
                              {"theta_deg", *errors_.back().theta_deg}};
  } else {
    summary["error_final"] = nullptr;
  }
  // Without truth, whether the belief collapsed to one mode: the first update with
  // at least kCollapsedMass inside the estimate's mode window, and how often after.
  constexpr double kCollapsedMass = 0.9;
  std::optional<int> collapsed;
  int collapsed_after = 0;
  for (std::size_t i = 0; i < mode_masses_.size(); ++i) {
    const bool one_mode = mode_masses_[i] >= kCollapsedMass;
    if (!collapsed && one_mode) collapsed = static_cast<int>(i) + 1;
    if (collapsed) collapsed_after += one_mode;
  }
  summary["mode"] = {
      {"mass_threshold", kCollapsedMass},
      {"first_collapsed_step", OptionalInt(collapsed)},
      {"fraction_collapsed_after_first",
       collapsed ? nlohmann::json(static_cast<double>(collapsed_after) /
                                  (static_cast<int>(mode_masses_.size()) - *collapsed + 1))
                 : nlohmann::json(nullptr)}};
  summary["tolerance"] = {{"xy_m", options_.tolerance.xy_m},
                          {"theta_deg", options_.tolerance.theta_deg}};
  summary["timing"] = {{"total_s", SecondsSince(start_)},
                       {"model_s", model_seconds_},
                       {"per_update_ms", step_ > 0 ? 1000.0 * filter_seconds_ / step_ : 0.0}};
  summary["grid"] = {{"nx", g.nx()},         {"ny", g.ny()},
                     {"ntheta", g.ntheta()}, {"xy_res", g.xy_res()},
                     {"cells", g.cells()},   {"free_xy_cells", grid_map_->free_cells}};
  // What ran: after a mid-run Vulkan failure, the CPU (naming the failed device).
  summary["backend"] = filter_->backend().Describe();
  summary["simd_target"] = kernels::ActiveTargetName();
  summary["sensor"] = {{"kind", SensorKindName(model_->rig.kind)},
                       {"beams", model_->rig.beams.size()},
                       {"range_tables", model_->tables->tables.size()},
                       {"max_range", model_->rig.binning.max_range},
                       {"bins", model_->rig.binning.num_bins()}};
  summary["readings"] = {{"used", readings_.used},
                         {"not_finite", readings_.not_finite},
                         {"non_positive", readings_.non_positive},
                         {"beyond_max", readings_.beyond_max}};
  summary["log"] = {{"file", options_.connect.empty() ? options_.log_path : options_.connect},
                    {"lines", log_stats.lines},
                    {"records", log_stats.records},
                    {"malformed_lines", log_stats.malformed},
                    {"skipped_by_type", log_stats.skipped_by_type},
                    {"other_sensor_scans", ignored_other_kind},
                    {"timestamps_backwards", timestamps_backwards_}};
  summary["resets"] = filter_->resets();
  summary["recovery"] = options_.recovery;
  summary["active_sensing"] = {{"policy", SensingPolicyName(options_.sensing)},
                               {"method", EntropyMethodName(options_.sensing_method)},
                               {"seed", options_.seed}};
  summary["peak_rss_mb"] = PeakResidentBytes() / 1048576.0;
  summary["map"] = options_.map_path;

  // Every output is attempted even when one fails (a vanished picture folder must
  // not cost the summary); the first failure is returned.
  Status first_failure;
  const auto note = [&first_failure](Status status) {
    if (first_failure.ok() && !status.ok()) first_failure = std::move(status);
  };
  if (!options_.png_dir.empty() && step_ > 0 && !PictureDue(step_, options_.png_every)) {
    note(WritePicture());
  }
  if (!options_.belief_out.empty()) {
    BeliefMetadata metadata;
    metadata.map_to_world = grid_map_->map_to_world;
    metadata.map_file = options_.map_path;
    metadata.extra = {{"step", step_}, {"log", options_.log_path}};
    note(SaveBelief(options_.belief_out, filter_->belief(), metadata));
  }
  if (!options_.summary_json.empty()) {
    note(WriteTextFileAtomically(options_.summary_json, summary.dump(2) + "\n"));
  }
  if (!first_failure.ok()) return first_failure.error();
  return summary;
}

}  // namespace

Result<nlohmann::json> RunLocalize(const LocalizeOptions& options,
                                   const ProgressCallback& progress) {
  Result<OccupancyMap> map = LoadMap(options.map_path);
  if (!map.ok()) return map.error();
  Result<GridMap> grid = BuildGridMap(std::make_shared<OccupancyMap>(std::move(map).value()),
                                      options.xy_res, options.angles);
  if (!grid.ok()) {
    Error error = grid.error();
    if (error.file.empty()) error.file = options.map_path;
    return error;
  }
  auto grid_map = std::make_shared<GridMap>(std::move(grid).value());

  // A live robot, or a log file.
  TcpLineSource* link = nullptr;
  std::unique_ptr<LogReader> live_reader;
  if (!options.connect.empty()) {
    Result<HostPort> address = ParseHostPort(options.connect, "--connect");
    if (!address.ok()) return address.error();
    LinkTimeouts timeouts;
    timeouts.stall_s = options.stall_timeout_s;
    Result<std::unique_ptr<TcpLineSource>> connected =
        TcpLineSource::Connect(address.value(), timeouts);
    if (!connected.ok()) return connected.error();
    link = connected.value().get();
    live_reader = std::make_unique<LogReader>(std::move(connected).value(), LogFormat::kCarmen);
  }
  Result<std::unique_ptr<LogReader>> opened =
      live_reader ? Result<std::unique_ptr<LogReader>>(std::move(live_reader))
                  : LogReader::Open(options.log_path, options.log_format);
  if (!opened.ok()) return opened.error();
  LogReader& reader = *opened.value();
  std::string stopped;  // why the run ended early, if it did
  // An error after the first update (a malformed line under --strict, an output
  // that can no longer be written): the outputs are finished, marked incomplete,
  // and then this error is returned.
  std::optional<Error> failure;
  ScanAssembler assembler(options.sensor);
  LocalizeSession session(options, progress);
  bool prepared = false;
  int steps = 0;
  int malformed_reported = 0;
  // Handles one completed scan; the first one also builds the model.
  auto handle = [&](const ScanEvent& scan) -> Status {
    if (!prepared) {
      Status ok = session.Prepare(grid_map, scan);
      if (!ok.ok()) return ok;
      prepared = true;
    }
    ++steps;
    return session.Process(scan);
  };
  const auto more = [&] { return options.max_steps <= 0 || steps < options.max_steps; };

  while (more()) {
    if (InterruptRequested()) {
      stopped = "interrupted";
      break;
    }
    Result<std::optional<LogRecord>> next = reader.Next();
    if (!next.ok()) {
      if (options.strict) {
        failure = next.error();
        break;
      }
      if (progress && malformed_reported++ < 5) {
        progress(LocalizeProgress{LocalizeProgress::Stage::kWarning,
                                  steps,
                                  0,
                                  0,
                                  {},
                                  "skipped: " + next.error().ToString()});
      }
      continue;
    }
    std::optional<ScanEvent> done =
        next.value() ? assembler.Add(*next.value()) : assembler.Finish();
    if (done) {
      Status ok = handle(*done);
      if (!ok.ok()) {
        failure = ok.error();
        break;
      }
    }
    if (!next.value()) break;
  }
  if (failure) {
    if (!prepared) return *failure;
    stopped = "error: " + failure->ToString();
  }
  // A lost peer, a truncated gzip log, an over-long line or a read error.
  if (stopped.empty() && !reader.source_status().ok()) {
    const Error& error = reader.source_status().error();
    stopped = link != nullptr ? error.message : error.ToString();
  }
  if (stopped.empty() && InterruptRequested()) stopped = "interrupted";
  const std::string source = options.connect.empty() ? options.log_path : options.connect;
  if (!prepared) {
    return MakeError(source, 0, "",
                     stopped.empty() ? "no " + SensorKindName(options.sensor) + " scans in the log"
                                     : stopped + " before the first scan");
  }
  Result<nlohmann::json> summary =
      session.Finish(reader.stats(), assembler.ignored_other_kind(), stopped);
  if (failure) return *failure;
  if (!summary.ok() || stopped.empty()) return summary;
  return MakeError(source, 0, "",
                   stopped + "; stopped after " + std::to_string(steps) +
                       " updates, partial outputs written (summary marked incomplete)");
}

}  // namespace amloc
