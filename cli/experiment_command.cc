#include <cstdio>
#include <memory>

#include "cli/commands.h"
#include "cli/common_options.h"
#include "cli/validators.h"
#include "engine/app/sensing_experiment.h"

namespace amloc::cli {
namespace {

struct SensingExperimentArgs {
  SensingExperimentOptions options;
  CommonOptions raw;
};

int RunSensingExperimentCommand(SensingExperimentArgs& args) {
  int last_run = 0;
  Result<SensingExperimentResult> result =
      RunSensingExperiment(args.options, [&](int run, const std::string& policy, int step) {
        if (run != last_run || step == args.options.steps) {
          std::fprintf(stderr, "amloc: run %d/%d %s, %d readings\n", run, args.options.runs,
                       policy.c_str(), step);
          last_run = run;
        }
      });
  if (!result.ok()) return ReportError(result.error());
  const int last = args.options.steps;
  std::printf("after %d readings, mean over %d runs:\n", last, args.options.runs);
  for (const SensingPolicyCurves& p : result.value().policies) {
    std::printf("  %-8s entropy %.3f nats  L1 error %.2f m, %.1f deg\n", p.policy.c_str(),
                p.entropy.mean[last], p.l1_xy_m.mean[last], p.l1_theta_deg.mean[last]);
  }
  std::printf(
      "wrote %s/{entropy,random}.csv, entropy.png, error_xy.png, error_theta.png, summary.json\n",
      args.options.out_dir.c_str());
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
  command->add_option("--out", sensing->options.out_dir, "Output directory")->required();
  CommandRunner navigation = AddNavigationExperimentCommand(*experiment);
  return [sensing, command, navigation]() -> int {
    if (!*command) return navigation();
    return RunSensingExperimentCommand(*sensing);
  };
}

}  // namespace amloc::cli
