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
  Result<nlohmann::json> report = RunEntropy(args.options);
  if (!report.ok()) return ReportError(report.error());
  const nlohmann::json& r = report.value();
  if (r.contains("warning")) {
    std::fprintf(stderr, "amloc: warning: %s\n", r["warning"].get<std::string>().c_str());
  }
  std::printf("%s expected entropy, prior entropy %.6f nats, %.2f ms on %s\n",
              r["method"].get<std::string>().c_str(), r["prior_entropy"].get<double>(),
              r["time_ms"].get<double>(), r["backend"].get<std::string>().c_str());
  std::printf("sensor  E[H] (nats)%s\n", r.contains("validation") ? "   exhaustive" : "");
  for (std::size_t i = 0; i < r["sensors"].size(); ++i) {
    std::printf("%6d  %11.6f", r["sensors"][i]["index"].get<int>(),
                r["sensors"][i]["expected_entropy"].get<double>());
    if (r.contains("validation")) {
      std::printf("  %11.6f", r["validation"]["exhaustive"][i].get<double>());
    }
    std::printf("\n");
  }
  std::printf("best sensor %d\n", r["best"].get<int>());
  if (r.contains("validation")) {
    const nlohmann::json& v = r["validation"];
    std::printf("against exhaustive (%.1f ms): max deviation %.3g nats (%.3g relative), best %s\n",
                v["exhaustive_ms"].get<double>(), v["max_abs_deviation"].get<double>(),
                v["max_rel_deviation"].get<double>(),
                v["best_agrees"].get<bool>() ? "agrees" : "differs");
  }
  return 0;
}

}  // namespace

CommandRunner AddEntropyCommand(CLI::App& app) {
  auto args = std::make_shared<EntropyArgs>();
  CLI::App* command = app.add_subcommand(
      "entropy", "Expected entropy of reading each sensor once, from a saved belief");
  AddCommonOptions(*command, args->options.world, args->raw);
  command->add_option("--belief", args->options.belief_path, "Belief .npy with its JSON sidecar")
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
  command
      ->add_option("--log", args->options.log_path, "Laser beam angles from this log's first scan")
      ->check(CLI::ExistingFile);
  command->add_option("--json", args->options.json_path, "Write the report as JSON");
  return RunWhenChosen(command, args, RunEntropyCommand);
}

}  // namespace amloc::cli
