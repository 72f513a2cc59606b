#include "engine/app/localize_run.h"

#include <cstdio>
#include <memory>
#include <optional>
#include <utility>
#include <vector>

#include "engine/app/belief_files.h"
#include "engine/app/belief_model.h"
#include "engine/app/localize_checkpoint.h"
#include "engine/app/localize_filter.h"
#include "engine/app/localize_outputs.h"
#include "engine/common/stopwatch.h"
#include "engine/io/belief_io.h"
#include "engine/log/scan_reader.h"
#include "engine/net/interrupt.h"
#include "engine/world/memory_budget.h"
#include "kernels/belief_kernels.h"

namespace amloc {
namespace {

// The most cells a side of an adaptive belief's picture grid.
constexpr int kPictureCells = 1200;

// The run in progress: its world and filter, and what it has seen so far.
class LocalizeSession {
 public:
  // A session; with `resume` (null otherwise) it goes on from that checkpoint.
  LocalizeSession(const LocalizeOptions& options, const ProgressCallback& progress,
                  const LocalizeCheckpoint* resume)
      : options_(options),
        progress_(progress),
        resume_(resume),
        selector_(options.sensing, options.sensing_method, options.seed),
        writer_(options.outputs, options.world.map_path, options.input.log_path) {}

  // Builds the world on `grid_map` for the rig of the first scan and opens the outputs.
  Status Prepare(std::shared_ptr<const GridMap> grid_map, const ScanEvent& first_scan);
  // Runs one update (motion, recovery, sensor) and records it.
  Status Process(const ScanEvent& scan);
  // Returns whether `scan` is one the resumed checkpoint already holds.
  bool Replaying() const { return resume_ != nullptr && step_ < resume_->state.step; }
  // Steps over a scan the checkpoint holds: its odometry and clock, and at the
  // checkpoint's own update the estimate the run reports.
  void Replay(const ScanEvent& scan);
  // Writes the final outputs and returns the summary of the run.
  // `first_malformed` names the first malformed lines skipped (all are counted).
  // `link` counts a live robot's drops under --reconnect (null otherwise).
  Result<LocalizeSummary> Finish(const ScanReader& reader, const std::string& stopped_reason,
                                 const std::vector<std::int64_t>& first_malformed,
                                 const LinkGaps* link);

 private:
  void Warn(const std::string& message) {
    if (progress_)
      progress_(LocalizeProgress{LocalizeProgress::Stage::kWarning, step_, 0, 0, {}, message});
  }
  // Returns the sensor update of `readings`: every beam, or the one the selector picks.
  ReadingCounts Correct(const std::vector<double>& readings, int& sensor);
  // Writes the picture of the belief now: the dense grid, or the adaptive
  // belief on its picture grid.
  Status WritePicture();
  // Remembers the update's estimate for the pictures and the summary.
  void Remember(const ScanEvent& scan, const PoseEstimate& estimate, double entropy,
                const Pose2& world);
  // Returns what a checkpoint of this run must share with the run resuming it.
  nlohmann::json Fingerprint() const;
  // Puts the filter and the counts where the checkpoint left them.
  Status Restore();
  // Writes the checkpoint after this update when one is due.
  Status CheckpointIfDue();

  const LocalizeOptions& options_;
  const ProgressCallback& progress_;
  const LocalizeCheckpoint* resume_;
  LocalizeFilter run_;
  BeliefFilter* filter_ = nullptr;
  PictureGrid picture_grid_;  // adaptive only, when pictures are asked for
  BeamSelector selector_;
  LocalizeWriter writer_;
  Pose2 previous_odom_;
  int step_ = 0;
  double filter_seconds_ = 0;
  ReadingCounts readings_;
  std::vector<StepError> errors_;
  std::vector<double> mode_masses_;
  Pose2 last_world_;
  PoseEstimate last_estimate_;
  std::optional<Pose2> last_truth_grid_;
  double last_entropy_ = 0;
  double first_timestamp_ = 0;  // the first scan's, the pictures' time origin
  double last_timestamp_ = 0;
  int timestamps_backwards_ = 0;
  int resets_before_ = 0;  // resets of the run a checkpoint came from
  Stopwatch run_time_;
};

Status LocalizeSession::Prepare(std::shared_ptr<const GridMap> grid_map,
                                const ScanEvent& first_scan) {
  Result<SensorRig> rig = RigForScan(first_scan, options_.world.sonar, options_.world.laser);
  if (!rig.ok()) return rig.error();
  Result<LocalizeFilter> run = BuildLocalizeFilter(
      std::move(grid_map), rig.value(), options_.world,
      [this](const std::string& m) {
        if (progress_) progress_(LocalizeProgress{LocalizeProgress::Stage::kModel, 0, 0, 0, {}, m});
      },
      [this](const std::string& m) { Warn(m); });
  if (!run.ok()) return run.error();
  run_ = std::move(run).value();
  filter_ = run_.filter;
  if (!run_.dense) {
    // What only the dense belief offers yet.
    const bool ranked = selector_.policy() == SensingPolicy::kEntropy;
    const char* needs_dense = ranked && selector_.method() != EntropyMethod::kExact
                                  ? "entropy_method"
                              : !options_.prior_belief.empty() ? "prior_belief"
                                                               : nullptr;
    if (needs_dense != nullptr) {
      return MakeError(
          "", 0, needs_dense,
          std::string("{") + needs_dense + "} needs the dense belief ({representation} dense)");
    }
    if (IsNpzPath(options_.outputs.belief_out)) {
      Status fits = run_.adaptive->CheckDenseFits();
      if (!fits.ok())
        return MakeError("", 0, "belief_out",
                         fits.error().message + "; a .npy path keeps the tiles");
    }
    if (!options_.outputs.png_dir.empty() &&
        options_.outputs.picture_theta == ThetaReduction::kSum) {
      // The adaptive picture is the largest value in each picture cell.
      return MakeError("", 0, "figures_theta",
                       "{figures_theta} sum needs the dense belief ({representation} dense)");
    }
    if (!options_.outputs.png_dir.empty()) {
      Result<PictureGrid> picture = run_.adaptive->MakePictureGrid(kPictureCells);
      if (!picture.ok()) return picture.error();
      picture_grid_ = std::move(picture).value();
    }
  }
  if (!options_.prior_belief.empty()) {
    Result<LoadedBelief> prior = LoadDenseBelief(options_.prior_belief, *run_.world.grid_map,
                                                 WorldMemoryLimit(options_.world));
    if (!prior.ok()) return prior.error();
    const GridGeometry& pg = prior.value().belief.geometry();
    const GridGeometry& g = run_.world.grid_map->geometry;
    if (pg.nx() != g.nx() || pg.ny() != g.ny() || pg.ntheta() != g.ntheta()) {
      return MakeError(options_.prior_belief, 0, "shape",
                       "prior belief grid differs from the map's grid at this resolution");
    }
    run_.dense->SetBelief(prior.value().belief);
  }
  previous_odom_ = first_scan.odom;
  if (resume_ == nullptr) return writer_.Open();
  Status restored = Restore();
  if (!restored.ok()) return restored;
  return writer_.Open(resume_->state.poses_bytes);
}

nlohmann::json LocalizeSession::Fingerprint() const {
  const GridGeometry& g = run_.world.grid_map->geometry;
  const OdometryNoise& n = options_.world.noise;
  // The compute backend's name ("cpu", "vulkan"): an adaptive run's coarse level's.
  const std::string backend =
      run_.adaptive ? run_.adaptive->coarse().Describe() : filter_->Describe();
  return {{"map", options_.world.map_path},
          {"log", options_.input.source()},
          {"xy_res", g.xy_res()},
          {"angles", g.ntheta()},
          {"backend", backend.substr(0, backend.find(' '))},
          {"representation", filter_->Representation()},
          {"model", RecordModel(*run_.world.model)},
          {"noise", {n.rot_per_rot, n.rot_per_trans, n.trans_per_trans, n.trans_per_rot}},
          {"recovery", options_.recovery},
          {"active_sensing", SensingPolicyName(options_.sensing)},
          {"entropy_method", EntropyMethodName(options_.sensing_method)},
          {"seed", options_.seed},
          {"prior_belief", options_.prior_belief},
          {"poses_csv", !options_.outputs.poses_csv.empty()}};
}

Status LocalizeSession::Restore() {
  const CheckpointState& state = resume_->state;
  Status same = CheckSameFingerprint(state.fingerprint, Fingerprint(), options_.resume);
  if (!same.ok()) return same;
  if (!selector_.SetEngineState(state.selector_state))
    return MakeError(options_.resume, 0, "selector_state", "not a random engine's state");
  if (run_.adaptive) {
    if (!resume_->adaptive)
      return MakeError(options_.resume, 0, "adaptive", "missing: not an adaptive run's checkpoint");
    Status restored = run_.adaptive->RestoreCheckpoint(*resume_->adaptive, options_.resume);
    if (!restored.ok()) return restored;
  } else {
    const GridGeometry& g = run_.world.grid_map->geometry;
    const GridGeometry& b = resume_->belief.geometry();
    if (resume_->adaptive || b.nx() != g.nx() || b.ny() != g.ny() || b.ntheta() != g.ntheta())
      return MakeError(options_.resume, 0, "shape", "the checkpoint's belief is not this grid's");
    run_.dense->SetBelief(resume_->belief);
  }
  readings_ = state.readings;
  errors_ = state.errors;
  mode_masses_ = state.mode_masses;
  timestamps_backwards_ = state.timestamps_backwards;
  resets_before_ = state.resets;
  filter_seconds_ = state.filter_seconds;
  return Status();
}

Status LocalizeSession::CheckpointIfDue() {
  const LocalizeOutputs& out = options_.outputs;
  if (out.checkpoint.empty() || step_ % out.checkpoint_every != 0) return Status();
  CheckpointState state;
  state.step = step_;
  state.fingerprint = Fingerprint();
  state.readings = readings_;
  state.errors = errors_;
  state.mode_masses = mode_masses_;
  state.timestamps_backwards = timestamps_backwards_;
  state.resets = resets_before_ + filter_->resets();
  state.filter_seconds = filter_seconds_;
  state.selector_state = selector_.EngineState();
  state.poses_bytes = writer_.poses_bytes();
  if (run_.adaptive) return WriteCheckpoint(out.checkpoint, state, run_.adaptive->SaveCheckpoint());
  return WriteCheckpoint(out.checkpoint, state, run_.dense->belief());
}

void LocalizeSession::Replay(const ScanEvent& scan) {
  ++step_;
  if (step_ == 1) first_timestamp_ = scan.timestamp;
  last_timestamp_ = scan.timestamp;
  previous_odom_ = scan.odom;
  if (step_ < resume_->state.step) return;
  const PoseEstimate estimate = filter_->Estimate();
  const Pose2 world =
      Compose(run_.world.grid_map->GridToWorld(estimate.pose), Inverse(scan.sensor_mount));
  Remember(scan, estimate, filter_->Entropy(), world);
}

void LocalizeSession::Remember(const ScanEvent& scan, const PoseEstimate& estimate, double entropy,
                               const Pose2& world) {
  last_world_ = world;
  last_entropy_ = entropy;
  last_truth_grid_.reset();
  if (scan.truth)
    last_truth_grid_ = run_.world.grid_map->WorldToGrid(Compose(*scan.truth, scan.sensor_mount));
  last_estimate_ = estimate;
}

Status LocalizeSession::WritePicture() {
  char caption[128];
  std::snprintf(caption, sizeof(caption), "update %d  ·  t = %.1f s  ·  H = %.2f nats", step_,
                last_timestamp_ - first_timestamp_, last_entropy_);
  if (!run_.adaptive) {
    Result<const Belief*> belief = filter_->DenseBelief();
    if (!belief.ok()) return belief.error();
    return writer_.WritePicture(step_, *belief.value(), *run_.world.grid_map, last_truth_grid_,
                                last_estimate_.pose, caption);
  }
  return writer_.WritePicture(step_, run_.adaptive->PictureMarginal(picture_grid_),
                              *picture_grid_.grid_map, last_truth_grid_, last_estimate_.pose,
                              caption);
}

ReadingCounts LocalizeSession::Correct(const std::vector<double>& readings, int& sensor) {
  sensor = -1;
  if (selector_.policy() == SensingPolicy::kAllBeams) return filter_->Correct(readings);
  // Only beams that returned a reading can be chosen: a no-reading teaches nothing.
  std::vector<int> candidates;
  for (std::size_t k = 0; k < readings.size(); ++k) {
    if (ClassifyReading(readings[k], run_.world.model->rig.binning) == ReadingClass::kValid) {
      candidates.push_back(static_cast<int>(k));
    }
  }
  if (candidates.empty()) return ReadingCounts();
  sensor = run_.dense
               ? selector_.Choose(*run_.dense, candidates)
               : selector_.ChooseByHistograms(*filter_, run_.world.model->likelihood, candidates);
  return filter_->CorrectBeam(sensor, readings[sensor]);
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
  if (step_ == 1) first_timestamp_ = scan.timestamp;
  last_timestamp_ = scan.timestamp;
  const Stopwatch update_time;
  if (step_ > 1) filter_->Predict(IncrementBetween(previous_odom_, scan.odom));
  if (step_ > 1 && options_.recovery > 0) filter_->MixUniform(options_.recovery);
  previous_odom_ = scan.odom;
  int sensor = -1;
  const ReadingCounts counts = Correct(ReadingsInRigOrder(run_.world.model->rig, scan), sensor);
  const double entropy = filter_->Entropy();
  const PoseEstimate estimate = filter_->Estimate();
  filter_seconds_ += update_time.Seconds();

  readings_.used += counts.used;
  readings_.not_finite += counts.not_finite;
  readings_.non_positive += counts.non_positive;
  readings_.beyond_max += counts.beyond_max;
  // The filter tracks the sensor's frame; report the robot's pose.
  const GridMap& grid_map = *run_.world.grid_map;
  const Pose2 world = Compose(grid_map.GridToWorld(estimate.pose), Inverse(scan.sensor_mount));
  const StepError error = ErrorAgainst(world, scan.truth);
  errors_.push_back(error);
  mode_masses_.push_back(estimate.mode_mass);
  Status recorded = writer_.AddUpdate(UpdateRow{step_, scan.timestamp, world, entropy, error,
                                                estimate.mode_mass, counts.used, sensor});
  if (!recorded.ok()) return recorded;
  Remember(scan, estimate, entropy, world);
  if (writer_.PictureDue(step_)) {
    Status written = WritePicture();
    if (!written.ok()) return written;
  }
  Status checkpointed = CheckpointIfDue();
  if (!checkpointed.ok()) return checkpointed;
  if (progress_) {
    progress_(LocalizeProgress{LocalizeProgress::Stage::kStep, step_, scan.timestamp, entropy,
                               error.xy_m, ""});
  }
  return Status();
}

Result<LocalizeSummary> LocalizeSession::Finish(const ScanReader& reader,
                                                const std::string& stopped_reason,
                                                const std::vector<std::int64_t>& first_malformed,
                                                const LinkGaps* link) {
  const GridMap& grid_map = *run_.world.grid_map;
  const GridGeometry& g = grid_map.geometry;
  const SensorModel& model = *run_.world.model;
  LocalizeSummary s;
  s.complete = stopped_reason.empty();
  s.stopped = stopped_reason;
  s.steps = step_;
  s.final_pose = last_world_;
  s.final_entropy = last_entropy_;
  s.metrics = ComputeMetrics(errors_, options_.tolerance);
  if (!errors_.empty() && errors_.back().xy_m) s.error_final = errors_.back();
  s.mode = ComputeModeCollapse(mode_masses_, 0.9);
  s.tolerance = options_.tolerance;
  s.timing = {run_time_.Seconds(), run_.world.model_seconds,
              step_ > 0 ? 1000.0 * filter_seconds_ / step_ : 0.0};
  s.grid = {g.nx(), g.ny(), g.ntheta(), g.xy_res(), g.cells(), grid_map.free_cells};
  s.representation = run_.Info();
  s.backend = filter_->Describe();
  s.simd_target = kernels::ActiveTargetName();
  s.sensor = {SensorKindName(model.rig.kind), model.rig.beams.size(), model.tables->tables.size(),
              model.rig.binning.max_range, model.rig.binning.num_bins()};
  s.readings = readings_;
  s.log = {options_.input.source(), reader.stats(),  reader.ignored_other_kind(),
           timestamps_backwards_,   first_malformed, std::nullopt};
  if (link != nullptr) s.log.link = *link;
  s.resets = resets_before_ + filter_->resets();
  s.recovery = options_.recovery;
  s.active_sensing = {SensingPolicyName(options_.sensing),
                      EntropyMethodName(options_.sensing_method), options_.seed};
  s.peak_rss_mb = PeakResidentBytes() / 1048576.0;
  s.map = options_.world.map_path;

  const LocalizeOutputs& out = options_.outputs;
  Status picture;
  if (step_ > 0 && !out.png_dir.empty() && !writer_.PictureDue(step_)) picture = WritePicture();
  Status written = writer_.Finish(s, run_, grid_map);
  if (!picture.ok()) return picture.error();
  if (!written.ok()) return written.error();
  return s;
}

}  // namespace

Result<LocalizeSummary> RunLocalize(const LocalizeOptions& options,
                                    const ProgressCallback& progress) {
  Status outputs = PrepareLocalizeOutputs(options.outputs);
  if (!outputs.ok()) return outputs.error();
  Result<std::shared_ptr<const OccupancyMap>> map = LoadWorldMap(options.world);
  if (!map.ok()) return map.error();
  Result<std::shared_ptr<const GridMap>> grid_map = BuildWorldGrid(map.value(), options.world);
  if (!grid_map.ok()) return grid_map.error();
  const bool live = !options.input.connect.empty();
  const bool reconnecting = live && options.input.reconnect_s > 0;
  const auto gaps = std::make_shared<LinkGaps>();
  Result<ScanReader> opened = OpenLogInput(options.input, options.world.sensor, gaps);
  if (!opened.ok()) return opened.error();
  ScanReader& reader = opened.value();

  std::string stopped;  // why the run ended early, if it did
  // An error after the first update (a malformed line under strict, an output
  // that can no longer be written): the outputs are finished, marked incomplete,
  // and then this error is returned.
  std::optional<Error> failure;
  std::optional<LocalizeCheckpoint> resume;
  if (!options.resume.empty()) {
    Result<LocalizeCheckpoint> read = ReadCheckpoint(options.resume);
    if (!read.ok()) return read.error();
    resume = std::move(read).value();
  }
  LocalizeSession session(options, progress, resume ? &*resume : nullptr);
  bool prepared = false;
  int steps = 0;
  std::vector<std::int64_t> first_malformed;  // the lines warned about
  int malformed = 0;
  while (options.input.max_steps <= 0 || steps < options.input.max_steps) {
    if (InterruptRequested()) {
      stopped = "interrupted";
      break;
    }
    Result<std::optional<ScanEvent>> scan = reader.Next();
    if (!scan.ok()) {
      if (options.input.strict) {
        failure = scan.error();
        break;
      }
      if (++malformed <= LocalizeSummary::kMalformedListed) {
        first_malformed.push_back(scan.error().line);
        if (progress) {
          progress(LocalizeProgress{LocalizeProgress::Stage::kWarning,
                                    steps,
                                    0,
                                    0,
                                    {},
                                    "skipped: " + scan.error().ToString()});
        }
      }
      continue;
    }
    if (!scan.value()) break;
    Status done = prepared ? Status() : session.Prepare(grid_map.value(), *scan.value());
    prepared = prepared || done.ok();
    if (done.ok()) {
      ++steps;
      if (session.Replaying()) {
        session.Replay(*scan.value());
      } else {
        done = session.Process(*scan.value());
      }
    }
    if (!done.ok()) {
      failure = done.error();
      break;
    }
  }
  if (progress && malformed > LocalizeSummary::kMalformedListed) {
    progress(LocalizeProgress{LocalizeProgress::Stage::kWarning,
                              steps,
                              0,
                              0,
                              {},
                              "skipped " +
                                  std::to_string(malformed - LocalizeSummary::kMalformedListed) +
                                  " more malformed lines (" + std::to_string(malformed) +
                                  " in all, counted in the summary)"});
  }
  if (!failure && session.Replaying()) {
    failure = MakeError(
        options.resume, 0, "resume",
        "the log ends after " + std::to_string(steps) + " updates, before the checkpoint's");
  }
  if (failure) {
    if (!prepared) return *failure;
    stopped = "error: " + failure->ToString();
  }
  // A lost peer, a truncated gzip log, an over-long line or a read error.
  if (stopped.empty() && !reader.source_status().ok()) {
    const Error& error = reader.source_status().error();
    stopped = live ? error.message : error.ToString();
  }
  if (stopped.empty() && InterruptRequested()) stopped = "interrupted";
  const std::string& source = options.input.source();
  if (!prepared) {
    if (!reader.format_verdict().ok()) return reader.format_verdict().error();
    if (!stopped.empty()) return MakeError(source, 0, "", stopped + " before the first scan");
    return NoScansError(source, options.world.sensor, reader.ignored_other_kind());
  }
  Result<LocalizeSummary> summary =
      session.Finish(reader, stopped, first_malformed, reconnecting ? gaps.get() : nullptr);
  if (failure) return *failure;
  if (!summary.ok() || stopped.empty()) return summary;
  return WithCode(MakeError(source, 0, "",
                            stopped + "; stopped after " + std::to_string(steps) +
                                " updates, partial outputs written (summary marked incomplete)"),
                  ErrorCode::kInterrupted);
}

}  // namespace amloc
