// `amloc study resolutions|active-sensing|kidnap`: studies over recorded logs.
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>
#include <optional>
#include <sstream>

#include "cli/commands.h"
#include "cli/common_options.h"
#include "cli/shard_options.h"
#include "cli/study_reports.h"
#include "cli/validators.h"
#include "engine/app/active_sensing_study.h"
#include "engine/app/kidnap_study.h"
#include "engine/app/resolution_study.h"
#include "engine/net/interrupt.h"

namespace amloc::cli {
namespace {

// Draws a progress bar on stderr (a line per run when stderr is not a terminal).
class ProgressBar {
 public:
  ProgressBar() : tty_(isatty(fileno(stderr))) {}

  void operator()(const StudyProgress& p) {
    if (!p.message.empty()) {
      EndLine();
      std::fprintf(stderr, "amloc: %s: %s\n", p.label.c_str(), p.message.c_str());
      return;
    }
    const double done =
        p.runs > 0
            ? ((p.run - 1) + (p.steps > 0 ? static_cast<double>(p.step) / p.steps : 1.0)) / p.runs
            : 0.0;
    if (!tty_) {
      if (p.step == p.steps)
        std::fprintf(stderr, "amloc: [%3.0f%%] run %d/%d %s done\n", 100 * done, p.run, p.runs,
                     p.label.c_str());
      return;
    }
    const auto now = std::chrono::steady_clock::now();
    if (p.step != p.steps && now - last_ < std::chrono::milliseconds(200)) return;
    last_ = now;
    constexpr int kWidth = 30;
    const int filled = static_cast<int>(done * kWidth + 0.5);
    std::fprintf(stderr, "\r[%s%s] %3.0f%%  run %d/%d %s: update %d/%d   ",
                 std::string(filled, '#').c_str(), std::string(kWidth - filled, '-').c_str(),
                 100 * done, p.run, p.runs, p.label.c_str(), p.step, p.steps);
    open_ = true;
  }
  // Finishes a bar left open on a terminal.
  void EndLine() {
    if (open_) std::fputc('\n', stderr);
    open_ = false;
  }

 private:
  bool tty_;
  bool open_ = false;
  std::chrono::steady_clock::time_point last_{};
};

// Parses "0.4,0.2,0.1" into numbers, each `what` (its test `is`); an error names
// `field` and the item at fault.
template <typename T>
Result<std::vector<T>> ParseList(const std::string& text, const std::string& field,
                                 const std::string& what, bool (*is)(T)) {
  std::vector<T> values;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ',')) {
    if (item.empty()) continue;
    std::istringstream number(item);
    T value{};
    if (!(number >> value) || !number.eof() || !is(value)) {
      return MakeError("", 0, field, "not " + what + ": '" + item + "'");
    }
    values.push_back(value);
  }
  if (values.empty()) return MakeError("", 0, field, "empty list");
  return values;
}

// Returns whether `value` is above zero.
template <typename T>
bool IsPositive(T value) {
  return value > T(0);
}

struct StudyArgs {
  LocalizeOptions options;
  CommonOptions raw;
  std::string out_dir;
  std::string format = "auto";
  // resolutions
  std::string xy_res = "0.4,0.2,0.1";
  std::string angles = "72,180,360";
  // active-sensing
  int runs = 4;
  int readings = 60;
  std::string starts;
  std::optional<ShardSpec> shard;                   // of every study but representations
  FigureFormat figure_format = FigureFormat::kPng;  // resolutions and active-sensing
  // kidnap
  std::string first = "0:25", second = "35:60";
  std::string recoveries = "0,0.05";
};

Status ResolveStudy(StudyArgs& args) {
  args.options.input.log_format = LogFormatOf(args.format);
  Status sensor = ResolveSensorFromLog(args.raw, args.options.input.log_path,
                                       args.options.input.log_format, false, args.options.world);
  if (!sensor.ok()) return sensor;
  InstallInterruptHandler();
  return Status();
}

// Returns the progress callback of a study: `bar` draws it, each run's label led
// by "shard K/N: " in a shard.
StudyProgressCallback ShardProgress(const std::shared_ptr<ProgressBar>& bar,
                                    const std::optional<ShardRequest>& shard) {
  const std::string prefix = shard ? "shard " + ShardName(shard->spec) + ": " : "";
  return [bar, prefix](StudyProgress p) {
    p.label = prefix + p.label;
    (*bar)(p);
  };
}

int RunResolutions(StudyArgs& args, const CLI::App& command) {
  ResolutionStudyOptions study;
  study.shard = ShardRequestOf(command, kResolutionStudyCommand, args.shard);
  if (SayIfShardComplete(study.shard, args.out_dir)) return 0;
  Status resolved = ResolveStudy(args);
  if (!resolved.ok()) return ReportError(resolved.error());
  study.base = args.options;
  study.out_dir = args.out_dir;
  study.figure_format = args.figure_format;
  Result<std::vector<double>> res =
      ParseList<double>(args.xy_res, "--xy-res", "a positive number", IsPositive);
  if (!res.ok()) return ReportError(res.error());
  Result<std::vector<int>> angles =
      ParseList<int>(args.angles, "--angles", "a positive number", IsPositive);
  if (!angles.ok()) return ReportError(angles.error());
  study.xy_res = res.value();
  study.angles = angles.value();
  auto bar = std::make_shared<ProgressBar>();
  Result<ResolutionStudyResult> result = RunResolutionStudy(study, ShardProgress(bar, study.shard));
  bar->EndLine();
  if (!result.ok()) return ReportError(result.error());
  if (study.shard) {
    SayShardDone(*study.shard, args.out_dir);
    return 0;
  }
  PrintResolutionTable(result.value());
  std::printf("wrote %s/resolutions.csv, summary.json and plots\n", args.out_dir.c_str());
  return 0;
}

int RunActiveSensing(StudyArgs& args, const CLI::App& command) {
  ActiveSensingStudyOptions study;
  study.shard = ShardRequestOf(command, kActiveSensingStudyCommand, args.shard);
  if (SayIfShardComplete(study.shard, args.out_dir)) return 0;
  Status resolved = ResolveStudy(args);
  if (!resolved.ok()) return ReportError(resolved.error());
  study.base = args.options;
  study.runs = args.runs;
  study.readings = args.readings;
  study.out_dir = args.out_dir;
  study.figure_format = args.figure_format;
  if (!args.starts.empty()) {
    Result<std::vector<int>> starts = ParseList<int>(args.starts, "--starts", "a scan number",
                                                     [](int start) { return start >= 0; });
    if (!starts.ok()) return ReportError(starts.error());
    study.start_scans = starts.value();
  }
  auto bar = std::make_shared<ProgressBar>();
  Result<ActiveSensingStudyResult> result =
      RunActiveSensingStudy(study, ShardProgress(bar, study.shard));
  bar->EndLine();
  if (!result.ok()) return ReportError(result.error());
  if (study.shard) {
    SayShardDone(*study.shard, args.out_dir);
    return 0;
  }
  const ActiveSensingStudyResult& s = result.value();
  const int last = s.readings - 1;
  std::printf("mean over %zu runs (start scans", s.start_scans.size());
  for (int start : s.start_scans) std::printf(" %d", start);
  std::printf("):\n");
  // Returns the curve's value at `at`, absent where no run had one.
  const auto at_reading = [](const MeanCurve& curve, int at) -> std::optional<double> {
    if (at >= static_cast<int>(curve.mean.size()) || !std::isfinite(curve.mean[at])) return {};
    return curve.mean[at];
  };
  for (const PolicyCurves& policy : s.policies) {
    std::printf("  %-8s", policy.policy.c_str());
    for (int at : {9, 19, last}) {
      if (at > last) continue;
      std::printf("  after %d: entropy ", at + 1);
      PrintOptional("%.2f", at_reading(policy.entropy, at));
      std::printf(" error ");
      PrintOptional("%.2f m", at_reading(policy.error_xy, at));
    }
    std::printf("  within %.1f m at the end: %d/%d\n", args.options.tolerance.xy_m,
                policy.runs_within_xy_at_end, policy.runs_with_truth);
  }
  const char* extension = NameOf(args.figure_format, kFigureFormatNames);
  std::printf("wrote %s/active_sensing.csv, entropy.%s, error_xy.%s, summary.json\n",
              args.out_dir.c_str(), extension, extension);
  return 0;
}

Result<SpliceSpec> ParseSplice(const std::string& first, const std::string& second) {
  SpliceSpec spec;
  if (std::sscanf(first.c_str(), "%d:%d", &spec.first_begin, &spec.first_end) != 2) {
    return MakeError("", 0, "--first", "expected BEGIN:END scan numbers");
  }
  if (std::sscanf(second.c_str(), "%d:%d", &spec.second_begin, &spec.second_end) != 2) {
    return MakeError("", 0, "--second", "expected BEGIN:END scan numbers");
  }
  return spec;
}

int RunKidnap(StudyArgs& args, const CLI::App& command) {
  KidnapStudyOptions study;
  study.shard = ShardRequestOf(command, kKidnapStudyCommand, args.shard);
  if (SayIfShardComplete(study.shard, args.out_dir)) return 0;
  Status resolved = ResolveStudy(args);
  if (!resolved.ok()) return ReportError(resolved.error());
  Result<SpliceSpec> spec = ParseSplice(args.first, args.second);
  if (!spec.ok()) return ReportError(spec.error());
  study.base = args.options;
  study.splice = spec.value();
  study.out_dir = args.out_dir;
  Result<std::vector<double>> recoveries =
      ParseList<double>(args.recoveries, "--recovery", "a number", [](double) { return true; });
  if (!recoveries.ok()) return ReportError(recoveries.error());
  study.recoveries = recoveries.value();
  auto bar = std::make_shared<ProgressBar>();
  Result<KidnapStudyResult> result = RunKidnapStudy(study, ShardProgress(bar, study.shard));
  bar->EndLine();
  if (!result.ok()) return ReportError(result.error());
  if (study.shard) {
    SayShardDone(*study.shard, args.out_dir);
    return 0;
  }
  std::printf(
      "wrote %s/kidnapped.log: scans %d-%d, then %d-%d carried away (kidnap before update "
      "%d)\n",
      args.out_dir.c_str(), study.splice.first_begin, study.splice.first_end - 1,
      study.splice.second_begin, study.splice.second_end - 1, result.value().splice_step);
  PrintKidnapRuns(result.value());
  return 0;
}

}  // namespace

CommandRunner AddStudyCommand(CLI::App& app) {
  auto res = std::make_shared<StudyArgs>();
  auto sensing = std::make_shared<StudyArgs>();
  auto kidnap = std::make_shared<StudyArgs>();
  CLI::App* study = app.add_subcommand(
      "study", "Studies over recorded logs: resolutions, active sensing, kidnapping");
  study->require_subcommand(1);
  const auto common = [](CLI::App* command, StudyArgs& args) {
    AddCommonOptions(*command, args.options.world, args.raw, SensorChoice::kFromLog);
    command
        ->add_option("--log", args.options.input.log_path, "Log: CARMEN text (.gz ok) or CMU Wean")
        ->required()
        ->check(CLI::ExistingFile);
    AddLogFormatOption(*command, args.format);
    command->add_option("--out", args.out_dir, "Output directory")->required();
    AddToleranceOptions(*command, args.options.tolerance);
    command->add_option("--seed", args.options.seed, "Seed of random beam choices");
  };

  CLI::App* resolutions = study->add_subcommand(
      "resolutions",
      "Global localization on every grid of --xy-res x --angles: time, memory, accuracy");
  common(resolutions, *res);
  // --xy-res and --angles of the common options take one number; lists here.
  resolutions->remove_option(resolutions->get_option("--xy-res"));
  resolutions->remove_option(resolutions->get_option("--angles"));
  resolutions->add_option("--xy-res", res->xy_res, "Comma-separated xy resolutions (m)");
  resolutions->add_option("--angles", res->angles, "Comma-separated angle counts");
  resolutions->add_option("--max-steps", res->options.input.max_steps,
                          "Updates per grid (0 = the whole log)");
  AddFigureFormatOption(*resolutions, res->figure_format);
  AddChoice(*resolutions, "--representation", res->options.world.representation,
            kRepresentationNames,
            "Belief: dense (grids over --memory-limit-gb refused), adaptive, or auto (dense "
            "where it fits)");
  AddShardOption(*resolutions, res->shard);

  CLI::App* active = study->add_subcommand(
      "active-sensing",
      "Replay one beam per scan, by expected entropy and at random, from several starts");
  sensing->options.world.xy_res =
      0.2;  // each replay ranks every beam by expected entropy: a coarse grid
  sensing->options.world.angles = 72;
  common(active, *sensing);
  active
      ->add_option("--runs", sensing->runs,
                   "Replays per policy, from start scans spread over the log")
      ->check(Positive());
  active->add_option("--readings", sensing->readings, "Readings (scans, one beam each) per replay")
      ->check(Positive());
  active->add_option("--starts", sensing->starts,
                     "Comma-separated 0-based start scans (instead of --runs)");
  AddChoice(*active, "--entropy-method", sensing->options.sensing_method, kEntropyMethodNames,
            "Expected entropy: exact, gaussian or exhaustive");
  AddFigureFormatOption(*active, sensing->figure_format);
  AddShardOption(*active, sensing->shard);

  CLI::App* kid = study->add_subcommand("kidnap",
                                        "Splice two pieces of a CARMEN log with continuous "
                                        "odometry; localize with --recovery values");
  common(kid, *kidnap);
  kid->add_option("--first", kidnap->first, "First piece: scans BEGIN:END (0-based, END excluded)");
  kid->add_option("--second", kidnap->second, "Second piece, where the robot is carried to");
  kid->add_option("--recovery", kidnap->recoveries,
                  "Comma-separated recovery shares to compare, a run each");
  kidnap->options.world.representation = Representation::kAuto;
  AddChoice(*kid, "--representation", kidnap->options.world.representation, kRepresentationNames,
            "Belief: dense, adaptive or auto (dense when it fits --memory-limit-gb)");
  AddShardOption(*kid, kidnap->shard);

  CommandRunner representations = AddRepresentationsStudy(*study);

  return [=]() -> int {
    if (!*study) return -1;
    if (*resolutions) return RunResolutions(*res, *resolutions);
    const int compared = representations();
    if (compared >= 0) return compared;
    if (*active) return RunActiveSensing(*sensing, *active);
    return RunKidnap(*kidnap, *kid);
  };
}

}  // namespace amloc::cli
