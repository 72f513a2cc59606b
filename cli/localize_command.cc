#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "cli/commands.h"
#include "cli/common_options.h"
#include "cli/validators.h"
#include "engine/app/localize_run.h"
#include "engine/net/interrupt.h"

namespace amloc::cli {
namespace {

struct LocalizeArgs {
  LocalizeOptions options;
  CommonOptions raw;
  std::string format = "auto";
  bool quiet = false;
};

// Prints a progress line on stderr at most twice a second (and every warning).
class ProgressPrinter {
 public:
  explicit ProgressPrinter(bool quiet) : quiet_(quiet), tty_(isatty(fileno(stderr))) {}

  void operator()(const LocalizeProgress& p) {
    if (p.stage == LocalizeProgress::Stage::kWarning) {
      EndLine();
      std::fprintf(stderr, "amloc: warning: %s\n", p.message.c_str());
      return;
    }
    if (quiet_) return;
    if (p.stage == LocalizeProgress::Stage::kModel) {
      std::fprintf(stderr, "amloc: %s\n", p.message.c_str());
      return;
    }
    const auto now = std::chrono::steady_clock::now();
    if (p.step > 1 && now - last_ < std::chrono::milliseconds(500)) return;
    last_ = now;
    char error[48] = "";
    if (p.error_xy_m) std::snprintf(error, sizeof(error), "  error %.2f m", *p.error_xy_m);
    std::fprintf(stderr, "%supdate %d  t=%.1f s  entropy %.3f%s%s", tty_ ? "\r" : "", p.step,
                 p.time, p.entropy, error, tty_ ? "   " : "\n");
    open_line_ = tty_;
  }
  // Finishes a progress line left open on a terminal.
  void EndLine() {
    if (open_line_) std::fputc('\n', stderr);
    open_line_ = false;
  }

 private:
  bool quiet_, tty_;
  bool open_line_ = false;
  std::chrono::steady_clock::time_point last_{};
};

// Returns the updates of --strip ("1,5,10,last": last is 0); throws a usage error.
std::vector<int> ParseStrip(const std::string& text) {
  std::vector<int> steps;
  std::stringstream in(text);
  for (std::string item; std::getline(in, item, ',');) {
    if (item == "last") {
      steps.push_back(0);
      continue;
    }
    char* end = nullptr;
    const long step = std::strtol(item.c_str(), &end, 10);
    if (item.empty() || *end != '\0' || step < 1 || step > 100000000) {
      throw CLI::ValidationError(
          "--strip", "expected updates >= 1 or last, like 1,5,10,last; got '" + item + "'");
    }
    steps.push_back(static_cast<int>(step));
  }
  if (steps.empty()) throw CLI::ValidationError("--strip", "expected at least one update");
  return steps;
}

int RunLocalizeCommand(LocalizeArgs& args) {
  if (args.options.input.log_path.empty() == args.options.input.connect.empty()) {
    return ReportError(MakeError("", 0, "--log", "give either --log FILE or --connect HOST:PORT"));
  }
  args.options.input.log_format = LogFormatOf(args.format);
  Status sensor =
      ResolveSensorFromLog(args.raw, args.options.input.log_path, args.options.input.log_format,
                           args.quiet, args.options.world);
  if (!sensor.ok()) return ReportError(sensor.error());
  InstallInterruptHandler();  // SIGINT/SIGTERM: write what we have, then exit non-zero
  auto printer = std::make_shared<ProgressPrinter>(args.quiet);
  Result<LocalizeSummary> summary =
      RunLocalize(args.options, [printer](const LocalizeProgress& p) { (*printer)(p); });
  printer->EndLine();
  if (!summary.ok()) return ReportError(summary.error());
  const LocalizeSummary& s = summary.value();
  std::printf("updates %d  final (%.3f, %.3f, %.1f deg)  entropy %.3f\n", s.steps, s.final_pose.x,
              s.final_pose.y, s.final_pose.theta * 180.0 / 3.14159265358979, s.final_entropy);
  if (s.metrics.first_within_step) {
    std::printf("first within tolerance at update %d, %.1f%% of updates within after it",
                *s.metrics.first_within_step,
                100.0 * s.metrics.fraction_within_after_first.value_or(0));
    if (s.metrics.converged_step) {
      std::printf(", converged from update %d", *s.metrics.converged_step);
    }
    std::printf("\n");
  } else if (s.error_final && s.error_final->xy_m) {
    std::printf("never within tolerance of the reference poses\n");
  }
  if (s.log.stats.malformed > 0) {
    std::printf("skipped %lld malformed log lines (first at line",
                static_cast<long long>(s.log.stats.malformed));
    for (std::size_t i = 0; i < s.log.first_malformed_lines.size(); ++i) {
      std::printf("%s %lld", i == 0 ? "" : ",",
                  static_cast<long long>(s.log.first_malformed_lines[i]));
    }
    std::printf(")\n");
  }
  std::printf("%.1f ms per update on %s (%s belief), grid %d x %d x %d, peak RSS %.0f MB\n",
              s.timing.per_update_ms, s.backend.c_str(), s.representation.name.c_str(), s.grid.nx,
              s.grid.ny, s.grid.ntheta, s.peak_rss_mb);
  return 0;
}

}  // namespace

CommandRunner AddLocalizeCommand(CLI::App& app) {
  auto args = std::make_shared<LocalizeArgs>();
  CLI::App* command = app.add_subcommand(
      "localize", "Passive global localization over a recorded log, from a uniform prior");
  AddCommonOptions(*command, args->options.world, args->raw, SensorChoice::kFromLog);
  command
      ->add_option("--log", args->options.input.log_path, "Log: CARMEN text (.gz ok) or CMU Wean")
      ->check(CLI::ExistingFile);
  command->add_option("--connect", args->options.input.connect,
                      "Instead of --log: a live robot's HOST:PORT streaming CARMEN lines");
  command
      ->add_option("--stall-timeout", args->options.input.stall_timeout_s,
                   "Live robot: seconds of silence after which it counts as lost")
      ->check(Positive());
  command
      ->add_option("--reconnect", args->options.input.reconnect_s,
                   "Live robot: a lost link is connected again for up to S seconds (0 = off), "
                   "keeping the belief; the summary counts the gaps")
      ->check(NonNegative());
  AddLogFormatOption(*command, args->format);
  command->add_option("--poses", args->options.outputs.poses_csv,
                      "Write one CSV row per sensor update");
  command->add_option("--summary", args->options.outputs.summary_json,
                      "Write the run's summary JSON");
  command->add_option("--belief-out", args->options.outputs.belief_out,
                      "Write the final belief (.npy + .json; an adaptive run writes its tiles)");
  command
      ->add_option("--belief", args->options.prior_belief,
                   "Start a dense run from this belief (.npy, dense or sparse) instead of uniform")
      ->check(CLI::ExistingFile);
  command->add_option("--checkpoint", args->options.outputs.checkpoint,
                      "Write the run's state and belief here (JSON + .npy) every "
                      "--checkpoint-every updates, to --resume it after a crash");
  command
      ->add_option("--checkpoint-every", args->options.outputs.checkpoint_every,
                   "Updates between checkpoints")
      ->check(Positive());
  command
      ->add_option("--resume", args->options.resume,
                   "Continue the run this checkpoint came from (same options and log)")
      ->check(CLI::ExistingFile);
  // --figures as in navigate and the experiments; --png, its former name, still works.
  CLI::Option* figures = command->add_option("--figures,--png", args->options.outputs.png_dir,
                                             "Write belief pictures into this directory");
  AddFigureFormatOption(*command, args->options.outputs.figure_format);
  command
      ->add_option_function<std::string>(
          "--figures-theta",
          [args](const std::string& how) {
            args->options.outputs.picture_theta =
                how == "sum" ? ThetaReduction::kSum : ThetaReduction::kMax;
          },
          "Pictures show, per cell, the belief's max over theta (sharp modes) or its sum "
          "(the position marginal)")
      ->check(CLI::IsMember({"max", "sum"}))
      ->default_str("max");
  command
      ->add_option_function<std::string>(
          "--strip",
          [args](const std::string& text) { args->options.outputs.strip = ParseStrip(text); },
          "Also these updates side by side in strip.png (or .pdf, .svg), e.g. 1,5,10,last "
          "(Fig. 14)")
      ->needs(figures);
  command
      ->add_option("--figures-every,--png-every", args->options.outputs.png_every,
                   "Picture at updates 1-5, every N-th and the last")
      ->check(Positive());
  command
      ->add_option("--max-steps", args->options.input.max_steps,
                   "Stop after N updates (0 = whole log)")
      ->check(NonNegative());
  AddToleranceOptions(*command, args->options.tolerance);
  args->options.world.representation = Representation::kAuto;
  AddChoice(*command, "--representation", args->options.world.representation, kRepresentationNames,
            "Belief: dense grid, adaptive (coarse level + fine tiles where the mass is, on the "
            "CPU), or auto (dense when it fits --memory-limit-gb)");
  AddChoice(*command, "--active-sensing", args->options.sensing, kSensingPolicyNames,
            "Read one beam per scan: entropy (min expected entropy) or random");
  AddChoice(*command, "--entropy-method", args->options.sensing_method, kEntropyMethodNames,
            "Expected entropy for --active-sensing entropy: exact, gaussian or exhaustive");
  command->add_option("--seed", args->options.seed, "Seed of --active-sensing random");
  command
      ->add_option("--recovery", args->options.recovery,
                   "Kidnapped robot: uniform share mixed into the belief each update (0 = off)")
      ->check(InRange(0.0, 1.0));
  command->add_flag("--strict", args->options.input.strict, "Stop at the first malformed log line");
  command->add_flag("--quiet", args->quiet, "No progress lines");
  return RunWhenChosen(command, args, RunLocalizeCommand);
}

}  // namespace amloc::cli
