#include <cstdio>
#include <memory>
#include <optional>

#include "cli/commands.h"
#include "cli/common_options.h"
#include "cli/experiment_reports.h"
#include "cli/shard_options.h"
#include "cli/validators.h"
#include "engine/app/sensing_experiment.h"

namespace amloc::cli {
namespace {

struct SensingExperimentArgs {
  SensingExperimentOptions options;
  CommonOptions raw;
  std::optional<ShardSpec> shard;
};

int RunSensingExperimentCommand(SensingExperimentArgs& args, const CLI::App& command) {
  SensingExperimentOptions& o = args.options;
  o.shard = ShardRequestOf(command, kSensingExperimentCommand, args.shard);
  if (SayIfShardComplete(o.shard, o.out_dir)) return 0;
  int last_run = 0;
  Result<SensingExperimentResult> result =
      RunSensingExperiment(o, [&](int run, const std::string& policy, int step) {
        if (run != last_run || step == o.steps) {
          std::fprintf(stderr, "amloc: %s %s, %d readings\n",
                       RunLabel(o.shard, run, o.runs).c_str(), policy.c_str(), step);
          last_run = run;
        }
      });
  if (!result.ok()) return ReportError(result.error());
  if (o.shard) {
    SayShardDone(*o.shard, o.out_dir);
    return 0;
  }
  PrintSensingCurves(result.value(), o.steps, o.runs);
  const char* extension = NameOf(o.figure_format, kFigureFormatNames);
  std::printf("wrote %s/{entropy,random}.csv, {entropy,error_xy,error_theta}.%s, summary.json\n",
              o.out_dir.c_str(), extension);
  return 0;
}

}  // namespace

CommandRunner AddExperimentCommand(CLI::App& app) {
  auto sensing = std::make_shared<SensingExperimentArgs>();
  CLI::App* experiment = app.add_subcommand("experiment", "The paper's experiments");
  experiment->require_subcommand(1);
  CLI::App* command = experiment->add_subcommand(
      "active-sensing",
      "Figs. 15-16: one sonar reading per step, by expected entropy or at random");
  AddCommonOptions(*command, sensing->options.world, sensing->raw, SensorChoice::kSonarOnly);
  command->add_option("--runs", sensing->options.runs, "Runs, each from a random true pose")
      ->check(Positive());
  command->add_option("--steps", sensing->options.steps, "Sonar readings per run")
      ->check(Positive());
  command->add_option("--seed", sensing->options.seed, "Seed of the start poses, motion and noise");
  AddChoice(*command, "--entropy-method", sensing->options.method, kEntropyMethodNames,
            "Expected entropy: exact, gaussian or exhaustive");
  command->add_flag("--validate", sensing->options.validate,
                    "Run exhaustive beside each ranking of the entropy policy (summary: "
                    "entropy.validation; gaussian falls back to exact where it cannot be trusted)");
  command->add_option("--out", sensing->options.out_dir, "Output directory")->required();
  AddFigureFormatOption(*command, sensing->options.figure_format);
  AddShardOption(*command, sensing->shard);
  CommandRunner navigation = AddNavigationExperimentCommand(*experiment);
  return [sensing, command, navigation]() -> int {
    if (!*command) return navigation();
    return RunSensingExperimentCommand(*sensing, *command);
  };
}

}  // namespace amloc::cli
