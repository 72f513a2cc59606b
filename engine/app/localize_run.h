// Passive global localization over a recorded log (`amloc localize`): load the
// map, build the sensor model from the log's first scan, run the filter over
// every scan from a uniform prior, and write poses, summary, belief and pictures.
#ifndef AMLOC_ENGINE_APP_LOCALIZE_RUN_H_
#define AMLOC_ENGINE_APP_LOCALIZE_RUN_H_

#include <cstdint>
#include <functional>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "engine/app/beam_selector.h"
#include "engine/app/localization_metrics.h"
#include "engine/common/status.h"
#include "engine/filter/motion_model.h"
#include "engine/filter/scheduler.h"
#include "engine/log/log_reader.h"
#include "engine/sensor/beam_model.h"
#include "engine/sensor/sensor_rig.h"

namespace amloc {

struct LocalizeOptions {
  std::string map_path;
  std::string log_path;
  // A live robot's HOST:PORT (docs/protocol.md); when set it replaces log_path.
  std::string connect;
  double stall_timeout_s = 10;  // live robot: silent this long counts as lost
  LogFormat log_format = LogFormat::kAuto;
  SensorKind sensor = SensorKind::kLaser;
  double xy_res = 0.1;
  int angles = 360;
  BackendRequest backend;
  SonarRingSpec sonar;
  LaserSpec laser;
  BeamModelParams beam_model;
  OdometryNoise noise;
  Tolerance tolerance;
  std::uint64_t memory_limit_bytes = 0;  // 0 = half of physical memory
  int max_steps = 0;                     // 0 = the whole log
  // Kidnapped robot: before each sensor update after the first, mix this share of
  // a uniform belief over the free cells into Bel (0 = off).
  double recovery = 0;
  bool strict = false;       // stop at the first malformed line
  std::string prior_belief;  // .npy to start from instead of uniform
  // Active sensing: one beam per scan, chosen by expected entropy or at random
  // (a faithful replay: the robot could have read any beam of the scan).
  SensingPolicy sensing = SensingPolicy::kAllBeams;
  EntropyMethod sensing_method = EntropyMethod::kExact;
  std::uint64_t seed = 1;
  // Outputs; empty = not written.
  std::string poses_csv;
  std::string summary_json;
  std::string belief_out;
  std::string png_dir;
  int png_every = 25;  // pictures at updates 1–5, every png_every-th, and the last
};

// What the caller hears while the run goes on (printing is the caller's).
struct LocalizeProgress {
  enum class Stage { kModel, kStep, kWarning } stage = Stage::kStep;
  int step = 0;
  double time = 0;
  double entropy = 0;
  std::optional<double> error_xy_m;
  std::string message;
};

using ProgressCallback = std::function<void(const LocalizeProgress&)>;

// Runs the localization and returns its summary (the JSON also written to
// options.summary_json). Errors: unreadable map or log, a refused grid, a log
// without scans of the chosen sensor, a malformed line under `strict`, an output
// that cannot be written. A run cut short (SIGINT/SIGTERM, a lost or stalled live
// robot, or any of those errors after the first update) writes its outputs with
// "complete": false and "stopped": why, and then returns an error. The poses CSV
// is streamed (a row per update, flushed); the summary, belief and pictures are
// each replaced atomically.
Result<nlohmann::json> RunLocalize(const LocalizeOptions& options,
                                   const ProgressCallback& progress);

}  // namespace amloc

#endif  // AMLOC_ENGINE_APP_LOCALIZE_RUN_H_
