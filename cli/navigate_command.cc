// `amloc navigate` (one closed-loop active-navigation run against the in-process
// simulator) and `amloc experiment active-navigation` (the paper's §4.1).
#include <algorithm>
#include <array>
#include <cstdio>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "cli/commands.h"
#include "cli/common_options.h"
#include "cli/experiment_reports.h"
#include "cli/shard_options.h"
#include "cli/validators.h"
#include "engine/app/navigate_run.h"
#include "engine/app/navigation_experiment.h"
#include "engine/app/simulate_run.h"

namespace amloc::cli {
namespace {

// Coarser than the paper's 0.1 m / 1° by default: the experiment runs many
// closed loops, and 0.5 m / 15° success does not need more.
constexpr double kNavXyRes = 0.1;
constexpr int kNavAngles = 72;

struct NavArgs {
  NavigateOptions options;
  CommonOptions raw;
  std::string start;
  std::string start_region;
  std::vector<std::string> policies;  // of `experiment active-navigation`, in the order given
  std::optional<ShardSpec> shard;     // of `experiment active-navigation`
  double scan_sigma_theta_deg = RadiansToDegrees(ScanEntropyParams{}.scan_sigma_theta);
};

// Adds the options of the navigation decision and the closed loop.
void AddNavOptions(CLI::App& command, NavArgs& args) {
  args.options.world.xy_res = kNavXyRes;
  args.options.world.angles = kNavAngles;
  AddCommonOptions(command, args.options.world, args.raw, SensorChoice::kSonarOnly);
  NavigateOptions& o = args.options;
  NavParams& nav = o.nav;
  o.world.representation = Representation::kDense;
  AddChoice(command, "--representation", o.world.representation, kRepresentationNames,
            "Belief: dense grid, or adaptive (coarse level + fine tiles on the CPU; each "
            "decision assembles it on the fine grid, which must fit); auto is dense here");
  command.add_option("--budget", o.budget_s, "Simulated seconds allowed to localize");
  AddFigureFormatOption(command, o.figure_format);
  command.add_option("--alpha", nav.alpha, "Eq. 9: weight of the path cost v(a) against E_a[H]");
  command.add_option("--target-spacing", nav.target_spacing, "Metres between target points");
  command.add_option("--target-reach", nav.target_reach, "Targets out to +-reach metres");
  command.add_option("--entropy-stride", nav.entropy_stride,
                     "E_a[H] on every n-th target point each way");
  command.add_option("--components", nav.mixture.components, "Gaussians of the belief's mixture");
  command
      .add_option("--scan-sigma-xy", nav.entropy.scan_sigma_xy,
                  "E_a[H] (mixture): metres one full scan pins the position down to")
      ->check(Positive());
  command
      .add_option("--scan-sigma-theta", args.scan_sigma_theta_deg,
                  "E_a[H] (mixture): degrees one full scan pins the heading down to")
      ->check(Positive());
  AddChoice(
      command, "--scan-information", nav.entropy.scan_information, kScanInformationNames,
      "E_a[H] (mixture): what a scan tells about the pose, fixed (--scan-sigma-xy, "
      "--scan-sigma-theta) or from the map's range tables over each component after the move");
  command.add_flag("--unscented-points", nav.entropy.unscented,
                   "E_a[H] (mixture): 7 points per component (mean and unscented) instead of its "
                   "mean");
  AddChoice(command, "--occupancy-method", nav.occupancy_method, kOccupancyMethodNames,
            "P_occ(a): mixture or exact");
  command.add_option("--occupancy-cost", nav.cost.occupancy_cost_per_m,
                     "Eq. 8: cost per metre of P_occ = 1");
  command.add_option("--travel-cost", nav.cost.travel_cost_per_m,
                     "Eq. 8: cost per metre of travel");
  command
      .add_option("--rate-overhead", nav.rate.overhead_s,
                  "lookahead: seconds a decision costs beyond the travel (tau)")
      ->check(CLI::NonNegativeNumber);
  command
      .add_option("--rate-occupancy-seconds", nav.rate.seconds_per_occupancy_cost,
                  "lookahead: seconds per unit of the path's occupancy cost")
      ->check(CLI::NonNegativeNumber);
  command
      .add_option("--rate-cruise-speed", nav.rate.cruise_speed,
                  "lookahead: m/s the path is expected to be driven at")
      ->check(Positive());
  command
      .add_option("--rate-horizon", nav.rate.horizon,
                  "lookahead: targets planned ahead; 2 also rates pairs of targets, a scan at "
                  "each, and drives to the first of the best")
      ->check(CLI::Range(1, kMaxScanStops));
  command.add_option("--success-mass", o.success_mass,
                     "Success: this share of Bel within 0.5 m and 15 deg of the truth");
}

// Returns the policies `--policies a,b,...` names, each once, in the order given.
Result<std::vector<NavPolicy>> ParsePolicyList(const std::vector<std::string>& names) {
  std::vector<NavPolicy> policies;
  for (const std::string& name : names) {
    Result<NavPolicy> policy = ParseName(name, kNavPolicyNames, "--policies");
    if (!policy.ok()) return policy.error();
    if (std::find(policies.begin(), policies.end(), policy.value()) != policies.end()) {
      return MakeError("", 0, "--policies", "names '" + name + "' twice");
    }
    policies.push_back(policy.value());
  }
  return policies;
}

Status ResolveNav(NavArgs& args) {
  args.options.nav.entropy.scan_sigma_theta = DegreesToRadians(args.scan_sigma_theta_deg);
  return {};
}

int RunNavigateCommand(NavArgs& args) {
  Status resolved = ResolveNav(args);
  if (!resolved.ok()) return ReportError(resolved.error());
  if (!args.start.empty()) {
    Result<Pose2> start = ParsePose(args.start, "--start");
    if (!start.ok()) return ReportError(start.error());
    Pose2 p = start.value();
    p.theta = DegreesToRadians(p.theta);  // --start takes degrees
    args.options.start = p;
  }
  Status outputs = PrepareNavigateOutputs(args.options);  // before the range tables are cast
  if (!outputs.ok()) return ReportError(outputs.error());
  Result<NavWorld> world = BuildNavWorld(args.options.world, args.options.nav);
  if (!world.ok()) return ReportError(world.error());
  double last_report = -10;
  Result<NavigateSummary> summary =
      RunNavigate(args.options, world.value(), [&](double t, double entropy, double mass) {
        if (t - last_report >= 10) {
          std::fprintf(stderr, "amloc: t=%.0f s entropy %.2f nats, mass near truth %.3f\n", t,
                       entropy, mass);
          last_report = t;
        }
      });
  if (!summary.ok()) return ReportError(summary.error());
  const NavigateSummary& s = summary.value();
  for (const std::string& w : s.backend_warnings) {
    std::fprintf(stderr, "amloc: warning: %s\n", w.c_str());
  }
  if (s.validation) {
    const ValidationTally& v = *s.validation;
    std::printf(
        "validation: %d decisions, %d targets; mixture - sampled E[H] %.3f nats on average "
        "(%.3f in size), at most %.3f in size (standard error %.3f); chosen target is the "
        "reference's best in %d, among its best two in %d\n",
        static_cast<int>(v.per_decision.size()), v.targets_compared,
        v.MeanDeviation().value_or(0.0), v.MeanAbsDeviation().value_or(0.0), v.max_abs_deviation,
        v.max_deviation_standard_error, v.chosen_agrees, v.chosen_in_best_two);
  }
  if (s.success) {
    std::printf(
        "%s: localized after %.1f s and %.1f m (%d scans, %d decisions, %.1f ms per decision)\n",
        NavPolicyName(args.options.policy).c_str(), *s.time_s, s.distance_m, s.scans, s.decisions,
        s.decision_ms_mean);
  } else {
    std::printf(
        "%s: not localized within %.0f s (%.1f m driven; final entropy %.2f, mass near truth "
        "%.3f)\n",
        NavPolicyName(args.options.policy).c_str(), args.options.budget_s, s.distance_m,
        s.final_state.entropy, s.final_state.mass_near_truth);
  }
  return 0;
}

int RunExperimentCommand(NavArgs& args, NavigationExperimentOptions& experiment,
                         const CLI::App& command) {
  experiment.shard = ShardRequestOf(command, kNavigationExperimentCommand, args.shard);
  if (SayIfShardComplete(experiment.shard, experiment.out_dir)) return 0;
  Status resolved = ResolveNav(args);
  if (!resolved.ok()) return ReportError(resolved.error());
  if (!args.start_region.empty()) {
    std::array<double, 4> box{};
    if (std::sscanf(args.start_region.c_str(), "%lf,%lf,%lf,%lf", &box[0], &box[1], &box[2],
                    &box[3]) != 4) {
      return ReportError(MakeError("", 0, "start_region", "expected x0,y0,x1,y1"));
    }
    experiment.start_region = box;
  }
  if (!args.policies.empty()) {
    Result<std::vector<NavPolicy>> policies = ParsePolicyList(args.policies);
    if (!policies.ok()) return ReportError(policies.error());
    experiment.policies = policies.value();
  }
  experiment.base = args.options;
  Result<NavigationExperimentSummary> summary =
      RunNavigationExperiment(experiment, [&](int run, NavPolicy policy, const NavigateSummary& r) {
        std::fprintf(stderr, "amloc: %s %-6s %s",
                     RunLabel(experiment.shard, run, experiment.runs).c_str(),
                     NavPolicyName(policy).c_str(), r.success ? "localized" : "failed");
        if (r.success) std::fprintf(stderr, " after %.1f s", *r.time_s);
        std::fprintf(stderr, "\n");
      });
  if (!summary.ok()) return ReportError(summary.error());
  if (experiment.shard) {
    SayShardDone(*experiment.shard, experiment.out_dir);
    return 0;
  }
  PrintNavigationTallies({summary.value().policies, summary.value().paired});
  std::printf("wrote %s/summary.json, runs.csv and a CSV per run\n", experiment.out_dir.c_str());
  return 0;
}

}  // namespace

CommandRunner AddNavigateCommand(CLI::App& app) {
  auto args = std::make_shared<NavArgs>();
  CLI::App* command = app.add_subcommand(
      "navigate", "One closed-loop active-navigation run against the in-process simulator");
  AddNavOptions(*command, *args);
  AddChoice(*command, "--policy", args->options.policy, kNavPolicyNames,
            "active (eq. 9, greedy), lookahead (information per second of travel), "
            "wander or wall");
  command->add_option("--start", args->start,
                      "True start pose x,y,theta (world, metres, degrees); default: random");
  command->add_option("--seed", args->options.seed, "Seed of the simulator and the random start");
  command->add_option("--path", args->options.path_csv,
                      "CSV of the true, odometry and estimated path");
  command->add_option("--belief-series", args->options.belief_csv,
                      "CSV per scan: entropy, estimate, error, mass near the truth");
  command->add_option("--decisions", args->options.decisions_csv, "CSV per decision");
  command->add_option("--summary", args->options.summary_json, "Summary JSON");
  command->add_option(
      "--figures", args->options.figures_dir,
      "Directory for Bel, P_occ, v, E[H], E[H]+alpha*v of the first decisions and the path");
  command->add_option("--figure-decisions", args->options.figure_decisions, "Decisions pictured");
  command->add_flag("--validate", args->options.validate,
                    "At each decision, the sampled full-grid E[H] beside the mixture's (summary: "
                    "validation)");
  command
      ->add_option("--validate-targets", args->options.validation.targets,
                   "Targets compared per decision: the chosen one and the best others")
      ->check(Positive());
  command
      ->add_option("--validate-samples", args->options.validation.samples,
                   "Draws of the sampled reference per target")
      ->check(InRange(2, 100000));
  command->add_flag("!--keep-going", args->options.stop_on_success,
                    "Run the whole budget after success");
  return RunWhenChosen(command, args, RunNavigateCommand);
}

CommandRunner AddNavigationExperimentCommand(CLI::App& experiment) {
  auto args = std::make_shared<NavArgs>();
  auto options = std::make_shared<NavigationExperimentOptions>();
  CLI::App* command = experiment.add_subcommand(
      "active-navigation",
      "Sec. 4.1: active, wander and wall policies from the same random starts");
  AddNavOptions(*command, *args);
  command->add_option("--runs", options->runs, "Start poses (each policy runs from each)")
      ->check(Positive());
  command->add_option(
      "--start-region", args->start_region,
      "World box x0,y0,x1,y1 of start poses (default: the map's corridor, else the whole map)");
  command->add_option("--seed", options->seed, "Seed of the start poses and simulators");
  command
      ->add_option("--policies", args->policies,
                   "Comma-separated policies to run from each start (default: "
                   "active,wander,wall; also lookahead)")
      ->delimiter(',');
  command->add_option("--out", options->out_dir, "Output directory")->required();
  command->add_flag("--figures", options->figures, "Decision pictures and the path of every run");
  AddShardOption(*command, args->shard);
  return [args, options, command]() -> int {
    if (!*command) return -1;
    return RunExperimentCommand(*args, *options, *command);
  };
}

}  // namespace amloc::cli
