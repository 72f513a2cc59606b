// `amloc study representations`: the dense and the adaptive belief side by side
// over one log, with the distance between their estimates at every update and
// between the beliefs at chosen updates.
#include <cstdio>
#include <fstream>
#include <memory>

#include "cli/commands.h"
#include "cli/common_options.h"
#include "cli/shard_options.h"
#include "cli/validators.h"
#include "engine/app/representation_comparison.h"
#include "engine/io/atomic_file.h"
#include "engine/io/directory.h"
#include "engine/io/json_optional.h"

namespace amloc::cli {
namespace {

struct RepresentationsArgs {
  LocalizeOptions options;
  CommonOptions raw;
  std::string format = "auto";
  std::string out_dir;
  std::vector<int> tv_steps{1, 2, 5, 10};
};

nlohmann::json MetricsJson(const LocalizationMetrics& m, double seconds, int steps) {
  return {{"first_within_step", OrNull(m.first_within_step)},
          {"fraction_within_after_first", OrNull(m.fraction_within_after_first)},
          {"median_error_xy_m", OrNull(m.median_error_xy_m)},
          {"filter_s", seconds},
          {"per_update_ms", steps > 0 ? 1000 * seconds / steps : 0.0}};
}

int RunRepresentations(RepresentationsArgs& args) {
  args.options.input.log_format = LogFormatOf(args.format);
  Status sensor = ResolveSensorFromLog(args.raw, args.options.input.log_path,
                                       args.options.input.log_format, false, args.options.world);
  if (!sensor.ok()) return ReportError(sensor.error());
  Status made = EnsureDirectory(args.out_dir, "out_dir");
  if (!made.ok()) return ReportError(made.error());
  Result<RepresentationComparison> compared = CompareRepresentations(args.options, args.tv_steps);
  if (!compared.ok()) return ReportError(compared.error());
  const RepresentationComparison& c = compared.value();

  std::string csv = "step,estimate_distance_m,heading_difference_deg,total_variation,tiled\n";
  nlohmann::json tv = nlohmann::json::array();
  double worst_distance = 0;
  for (const RepresentationStep& s : c.steps) {
    char row[160];
    std::snprintf(row, sizeof(row), "%d,%.6f,%.4f,%s,%d\n", s.step, s.estimate_distance_m,
                  s.heading_difference_deg,
                  s.total_variation ? std::to_string(*s.total_variation).c_str() : "", s.tiled);
    csv += row;
    worst_distance = std::max(worst_distance, s.estimate_distance_m);
    if (s.total_variation)
      tv.push_back({{"step", s.step}, {"total_variation", *s.total_variation}});
  }
  const int steps = static_cast<int>(c.steps.size());
  nlohmann::json summary = {
      {"steps", steps},
      {"coarse_level", {{"xy_factor", c.level.xy_factor}, {"angle_factor", c.level.angle_factor}}},
      {"handoffs", c.handoffs},
      {"respreads", c.respreads},
      {"peak_tiles", c.peak_tiles},
      {"max_estimate_distance_m", worst_distance},
      {"total_variation", tv},
      {"dense", MetricsJson(c.dense, c.dense_seconds, steps)},
      {"adaptive", MetricsJson(c.adaptive, c.adaptive_seconds, steps)}};
  Status written = WriteTextFileAtomically(args.out_dir + "/representations.csv", csv);
  if (written.ok()) {
    written = WriteTextFileAtomically(args.out_dir + "/summary.json", summary.dump(2) + "\n");
  }
  if (!written.ok()) return ReportError(written.error());

  std::printf(
      "%d updates; coarse level %d x cells, %d x angle bins; %d handoff(s), %d respread(s), "
      "at most %zu tiles\n",
      steps, c.level.xy_factor, c.level.angle_factor, c.handoffs, c.respreads, c.peak_tiles);
  std::printf("estimates at most %.3f m apart\n", worst_distance);
  for (const RepresentationStep& s : c.steps) {
    if (s.total_variation)
      std::printf("update %4d: total variation %.2e%s\n", s.step, *s.total_variation,
                  s.tiled ? " (tiles)" : " (coarse level)");
  }
  for (auto [name, m, seconds] : {std::make_tuple("dense", c.dense, c.dense_seconds),
                                  std::make_tuple("adaptive", c.adaptive, c.adaptive_seconds)}) {
    std::printf("%-8s: first fix at update ", name);
    if (m.first_within_step) {
      std::printf("%d", *m.first_within_step);
    } else {
      std::printf("-");
    }
    std::printf(", %.1f ms per update\n", steps > 0 ? 1000 * seconds / steps : 0.0);
  }
  return 0;
}

}  // namespace

CommandRunner AddRepresentationsStudy(CLI::App& study) {
  auto args = std::make_shared<RepresentationsArgs>();
  CLI::App* command = study.add_subcommand(
      "representations",
      "Dense and adaptive belief side by side over a log: estimates and total variation");
  AddCommonOptions(*command, args->options.world, args->raw, SensorChoice::kFromLog);
  command
      ->add_option("--log", args->options.input.log_path, "Log: CARMEN text (.gz ok) or CMU Wean")
      ->required()
      ->check(CLI::ExistingFile);
  AddLogFormatOption(*command, args->format);
  command->add_option("--out", args->out_dir, "Output directory")->required();
  command
      ->add_option("--max-steps", args->options.input.max_steps,
                   "Stop after N updates (0 = whole log)")
      ->check(NonNegative());
  command
      ->add_option("--tv-at", args->tv_steps,
                   "Updates at which to measure the total variation (and the last)")
      ->delimiter(',');
  command
      ->add_option("--recovery", args->options.recovery,
                   "Uniform share mixed into both beliefs each update (0 = off)")
      ->check(CLI::Range(0.0, 1.0));
  AddToleranceOptions(*command, args->options.tolerance);
  AddShardRefusal(*command,
                  "the study is one run: the dense and the adaptive belief step through the "
                  "log together, compared at every update");
  return RunWhenChosen(command, args, &RunRepresentations);
}

}  // namespace amloc::cli
