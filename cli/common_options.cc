#include "cli/common_options.h"

#include <cstdio>
#include <filesystem>
#include <iostream>

#include "cli/exit_codes.h"
#include "cli/flag_names.h"
#include "cli/validators.h"
#include "engine/log/scan_reader.h"

namespace amloc::cli {
namespace {

// Copies the textual choices into `options`; returns an error for a bad choice.
Status Resolve(const CommonOptions& raw, WorldOptions& options) {
  options.sensor = raw.sensor == "sonar" ? SensorKind::kSonar : SensorKind::kLaser;
  Result<BackendKind> backend = ParseBackendKind(raw.backend);
  if (!backend.ok()) return backend.error();
  options.backend.kind = backend.value();
  options.memory_limit_bytes = static_cast<std::uint64_t>(raw.memory_limit_gb * 1073741824.0);
  return Status();
}

// Adds the non-negative option `flag`, typed in a unit with degrees and stored
// as `value` = typed × `per_degree` (its radian form); shows the default as typed.
void AddRadiansOption(CLI::App& command, const std::string& flag, double& value, double per_degree,
                      const std::string& help) {
  char shown[32];
  std::snprintf(shown, sizeof(shown), "%.6g", value / per_degree);
  command
      .add_option_function<double>(
          flag, [&value, per_degree](double typed) { value = typed * per_degree; }, help)
      ->check(NonNegative())
      ->default_str(shown);
}

}  // namespace

void AddCommonOptions(CLI::App& command, WorldOptions& options, CommonOptions& raw,
                      SensorChoice sensors) {
  command.add_option("--map", options.map_path, "Map: ROS map_server YAML, or a CMU .dat[.gz] map")
      ->required()
      ->check(CLI::ExistingFile);
  command.add_option("--xy-res", options.xy_res, "Grid cell size in metres")->check(Positive());
  command.add_option("--angles", options.angles, "Heading bins over 360 degrees")
      ->check(InRange(1, 36000));
  if (sensors == SensorChoice::kSonarOnly) {
    raw.sensor = "sonar";
  } else if (sensors == SensorChoice::kFromLog || sensors == SensorChoice::kFromBelief) {
    raw.sensor = "auto";
    const std::string source = sensors == SensorChoice::kFromLog
                                   ? "the log's first scan; laser on a live link"
                                   : "as the belief's sidecar records; laser without a record";
    command
        .add_option("--sensor", raw.sensor, "Range sensor: sonar, laser, or auto (" + source + ")")
        ->check(CLI::IsMember({"auto", "sonar", "laser"}));
  } else {
    command.add_option("--sensor", raw.sensor, "Range sensor: sonar or laser")
        ->check(CLI::IsMember({"sonar", "laser"}));
  }
  if (sensors != SensorChoice::kSonarOnly) {
    command
        .add_option("--beams", options.laser.beams,
                    "Laser beams used per scan, evenly spaced (0 = all)")
        ->check(NonNegative());
    command
        .add_option("--laser-max-range", options.laser.max_range,
                    "Laser readings beyond this (m) are no-readings")
        ->check(Positive());
  }
  command.add_option("--sonar-max-range", options.sonar.max_range, "Sonar maximum range (m)")
      ->check(Positive());
  command
      .add_option("--range-bin", options.laser.bin_width,
                  "Range bin width in metres (both sensors)")
      ->check(Positive())
      ->each([&options](const std::string&) { options.sonar.bin_width = options.laser.bin_width; });
  BeamModelParams& beam = options.beam_model;
  command.add_option("--hit-sigma", beam.hit_sigma, "Beam model: std. dev. of a hit (m)")
      ->check(Positive());
  command
      .add_option("--short-lambda", beam.short_lambda, "Beam model: rate of short readings (1/m)")
      ->check(Positive());
  command.add_option("--weight-hit", beam.weight_hit, "Beam model: weight of hits")
      ->check(NonNegative());
  command.add_option("--weight-short", beam.weight_short, "Beam model: weight of short readings")
      ->check(NonNegative());
  command.add_option("--weight-max", beam.weight_max, "Beam model: weight of max-range readings")
      ->check(NonNegative());
  command
      .add_option("--weight-random", beam.weight_random, "Beam model: weight of random readings")
      ->check(Positive());
  OdometryNoise& noise = options.noise;
  AddRadiansOption(command, "--noise-rot-per-rot", noise.rot_per_rot, 1.0,
                   "Odometry: deg of noise per deg turned");
  AddRadiansOption(command, "--noise-rot-per-trans", noise.rot_per_trans, DegreesToRadians(1.0),
                   "Odometry: deg of noise per metre driven");
  command
      .add_option("--noise-trans-per-trans", noise.trans_per_trans,
                  "Odometry: m of noise per metre driven")
      ->check(NonNegative());
  AddRadiansOption(command, "--noise-trans-per-rot", noise.trans_per_rot,
                   1.0 / DegreesToRadians(1.0), "Odometry: m of noise per deg turned");
  command.add_option("--backend", raw.backend, "Compute backend: auto, cpu or vulkan")
      ->check(CLI::IsMember({"auto", "cpu", "vulkan"}));
  command.add_option("--threads", options.backend.threads, "Worker threads (0 = all cores)")
      ->check(NonNegative());
  command
      .add_option("--memory-limit-gb", raw.memory_limit_gb,
                  "Refuse grids needing more (GiB; 0 = half of physical memory)")
      ->check(NonNegative());
  // The textual choices become WorldOptions once the command line is parsed.
  command.parse_complete_callback([&raw, &options] {
    const Status resolved = Resolve(raw, options);
    if (!resolved.ok()) throw CLI::ValidationError(WithFlagNames(resolved.error()).ToString());
  });
}

void AddFigureFormatOption(CLI::App& command, FigureFormat& format) {
  AddChoice(command, "--figure-format", format, kFigureFormatNames,
            "Figures as png, or as vectors for LaTeX: pdf or svg");
}

void AddToleranceOptions(CLI::App& command, Tolerance& tolerance) {
  command.add_option("--tolerance-xy", tolerance.xy_m, "Within tolerance: metres")
      ->check(Positive());
  command.add_option("--tolerance-theta", tolerance.theta_deg, "Within tolerance: degrees")
      ->check(Positive());
}

void AddLogFormatOption(CLI::App& command, std::string& format) {
  command.add_option("--format", format, "Log format")
      ->check(CLI::IsMember({"auto", "carmen", "wean"}));
}

LogFormat LogFormatOf(const std::string& format) {
  return format == "carmen" ? LogFormat::kCarmen
         : format == "wean" ? LogFormat::kWean
                            : LogFormat::kAuto;
}

Status ResolveSensorFromLog(const CommonOptions& raw, const std::string& log_path, LogFormat format,
                            bool quiet, WorldOptions& options) {
  if (raw.sensor != "auto" || log_path.empty()) return Status();
  std::error_code error;
  if (std::filesystem::exists(log_path, error) &&
      !std::filesystem::is_regular_file(log_path, error)) {
    // A pipe can be read once: the first scan read here would be lost to the run.
    return MakeError(log_path, 0, "sensor",
                     "the log is not a regular file (a pipe?), and auto would read its first scan "
                     "before the run; name the sensor (sonar or laser)");
  }
  Result<SensorKind> kind = FirstScanKind(log_path, format);
  if (!kind.ok()) return Status();  // the run itself reports an unreadable log or no scans
  options.sensor = kind.value();
  if (!quiet) {
    std::cerr << "amloc: sensor: " << SensorKindName(kind.value())
              << " (the log's first scan; --sensor to choose)\n";
  }
  return Status();
}

int ReportError(const Error& error) {
  std::cerr << "amloc: error: " << WithFlagNames(error).ToString() << "\n";
  return ExitCodeOf(error);
}

}  // namespace amloc::cli
