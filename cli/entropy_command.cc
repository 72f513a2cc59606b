#include <cstdio>
#include <memory>

#include "cli/commands.h"
#include "cli/common_options.h"
#include "engine/app/entropy_run.h"

namespace amloc::cli {
namespace {

struct EntropyArgs {
  EntropyOptions options;
  CommonOptions raw;
};

int RunEntropyCommand(EntropyArgs& args) {
  Result<EntropyRunResult> result = RunEntropy(args.options);
  if (!result.ok()) return ReportError(result.error());
  for (const std::string& warning : result.value().warnings) {
    std::fprintf(stderr, "amloc: warning: %s\n", warning.c_str());
  }
  const EntropyReport& r = result.value().report;
  std::printf("%s expected entropy, prior entropy %.6f nats, %.2f ms on %s\n",
              EntropyMethodName(r.method).c_str(), r.prior_entropy, r.time_ms, r.ran_on.c_str());
  if (r.gaussian) {
    std::printf("mixture: %d cells holding %.1f%% of the belief, shape gap %.4f nats\n",
                r.gaussian->cells, 100 * r.gaussian->coverage, r.gaussian->shape_gap);
  }
  if (!r.fallback.empty()) std::printf("fell back to exact: %s\n", r.fallback.c_str());
  std::printf("sensor  E[H] (nats)%s\n", r.validation ? "   exhaustive" : "");
  for (std::size_t i = 0; i < r.sensors.size(); ++i) {
    std::printf("%6d  %11.6f", r.sensors[i], r.expected_entropy[i]);
    if (r.validation) std::printf("  %11.6f", r.validation->exhaustive[i]);
    std::printf("\n");
  }
  std::printf("best sensor %d\n", r.best);
  if (r.validation) {
    const EntropyValidation& v = *r.validation;
    std::printf("against exhaustive (%.1f ms): max deviation %.3g nats (%.3g relative), best %s\n",
                v.exhaustive_ms, v.max_abs_deviation, v.max_rel_deviation,
                v.best_agrees ? "agrees" : "differs");
  }
  return 0;
}

}  // namespace

CommandRunner AddEntropyCommand(CLI::App& app) {
  auto args = std::make_shared<EntropyArgs>();
  CLI::App* command = app.add_subcommand(
      "entropy", "Expected entropy of reading each sensor once, from a saved belief");
  AddCommonOptions(*command, args->options.world, args->raw, SensorChoice::kFromBelief);
  command
      ->add_option("--belief", args->options.belief_path,
                   "Belief .npy with its JSON sidecar: dense, or an adaptive run's sparse tiles "
                   "(exact method)")
      ->required()
      ->check(CLI::ExistingFile);
  AddChoice(*command, "--method", args->options.request.method, kEntropyMethodNames,
            "Expected entropy: exhaustive, exact or gaussian");
  command->add_flag("--validate", args->options.request.validate,
                    "Also run exhaustive and report the deviation");
  command->add_option("--gaussian-threshold", args->options.request.mixture.threshold,
                      "gaussian: maxima above this fraction of the peak");
  command->add_option("--gaussian-components", args->options.request.mixture.components,
                      "gaussian: at most this many Gaussians");
  command->add_flag_function(
      "--no-fallback", [args](std::int64_t) { args->options.request.gaussian_fallback = false; },
      "gaussian: the mixture's values even where its check distrusts them (else exact's)");
  command
      ->add_option("--log", args->options.log_path, "Laser beam angles from this log's first scan")
      ->check(CLI::ExistingFile);
  command->add_option("--json", args->options.json_path, "Write the report as JSON");
  return [command, args]() -> int {
    if (!*command) return -1;
    // What was not given comes from the belief's sidecar, where it records it.
    const auto given = [command](std::initializer_list<const char*> flags) {
      for (const char* flag : flags) {
        if (command->count(flag) > 0) return true;
      }
      return false;
    };
    EntropyOptions::FromBelief& from = args->options.from_belief;
    from.sensor = args->raw.sensor == "auto";
    from.beams = !given({"--beams"});
    from.ranges = !given({"--laser-max-range", "--sonar-max-range", "--range-bin"});
    from.beam_model = !given({"--hit-sigma", "--short-lambda", "--weight-hit", "--weight-short",
                              "--weight-max", "--weight-random"});
    args->options.grid_given = given({"--xy-res", "--angles"});
    return RunEntropyCommand(*args);
  };
}

}  // namespace amloc::cli
