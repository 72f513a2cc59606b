// `amloc merge --out DIR SHARD_DIR…`: the shards of one sharded experiment or
// study assembled into the outputs one unsharded run writes.
#include <cstdio>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "cli/commands.h"
#include "cli/common_options.h"
#include "cli/experiment_reports.h"
#include "cli/shard_options.h"
#include "cli/study_reports.h"
#include "engine/app/active_sensing_assembly.h"
#include "engine/app/kidnap_assembly.h"
#include "engine/app/navigation_assembly.h"
#include "engine/app/resolution_assembly.h"
#include "engine/app/sensing_assembly.h"
#include "engine/app/shard.h"

namespace amloc::cli {
namespace {

struct MergeArgs {
  std::string out_dir;
  std::vector<std::string> shard_dirs;
};

// Tells a plot that could not be drawn on stderr; the merge goes on.
void Warn(const std::string& message) {
  std::fprintf(stderr, "amloc: warning: %s\n", message.c_str());
}

// Assembles into `dir`, which holds every shard's files, the outputs of the sweep
// whose shards `m` describes (figures as `format`), and prints what its unsharded
// run prints.
using Assembler =
    std::function<Status(const ShardManifest& m, const std::string& dir, FigureFormat format)>;

// Returns the assembler of each command that takes --shard, by its manifest name.
const std::map<std::string, Assembler>& Assemblers() {
  static const std::map<std::string, Assembler> kAssemblers = {
      {kSensingExperimentCommand,
       [](const ShardManifest& m, const std::string& dir, FigureFormat format) -> Status {
         Result<SensingExperimentResult> result =
             AssembleSensingExperiment(dir, m.runs, m.settings, format);
         if (!result.ok()) return result.error();
         PrintSensingCurves(result.value(), m.settings.value("steps", 0), m.runs);
         return Status();
       }},
      {kNavigationExperimentCommand,  // each run drew its own figures
       [](const ShardManifest& m, const std::string& dir, FigureFormat) -> Status {
         Result<NavigationTallies> tallies = AssembleNavigationExperiment(dir, m.runs, m.settings);
         if (!tallies.ok()) return tallies.error();
         PrintNavigationTallies(tallies.value());
         return Status();
       }},
      {kActiveSensingStudyCommand,
       [](const ShardManifest& m, const std::string& dir, FigureFormat format) -> Status {
         Result<ActiveSensingStudyResult> result =
             AssembleActiveSensingStudy(dir, m.runs, m.settings, format, Warn);
         return result.ok() ? Status() : Status(result.error());
       }},
      {kResolutionStudyCommand,
       [](const ShardManifest& m, const std::string& dir, FigureFormat format) -> Status {
         Result<ResolutionStudyResult> result =
             AssembleResolutionStudy(dir, m.runs, m.settings, format, Warn);
         if (!result.ok()) return result.error();
         PrintResolutionTable(result.value());
         return Status();
       }},
      {kKidnapStudyCommand,  // draws no figures
       [](const ShardManifest& m, const std::string& dir, FigureFormat) -> Status {
         Result<KidnapStudyResult> result = AssembleKidnapStudy(dir, m.runs, m.settings);
         if (!result.ok()) return result.error();
         PrintKidnapRuns(result.value());
         return Status();
       }},
  };
  return kAssemblers;
}

int RunMerge(MergeArgs& args) {
  Result<ShardSet> set = ReadShardSet(args.shard_dirs);
  if (!set.ok()) return ReportError(set.error());
  const ShardManifest& first = set.value().shards.front();
  const auto assembler = Assemblers().find(first.command);
  if (assembler == Assemblers().end()) {
    return ReportError(MakeError(set.value().dirs.front() + "/" + kShardManifestName, 0, "command",
                                 "'" + first.command + "' cannot be merged"));
  }
  for (std::size_t k = 0; k < set.value().shards.size(); ++k) {
    std::fprintf(stderr, "amloc: shard %s done (%zu runs) in %s\n",
                 ShardName(set.value().shards[k].shard).c_str(),
                 set.value().shards[k].run_indices.size(), set.value().dirs[k].c_str());
  }
  // The figures are drawn as the shards were asked to draw them (every shard alike).
  const Result<FigureFormat> figures =
      ParseName(first.options.value("--figure-format", "png"), kFigureFormatNames, "options");
  if (!figures.ok()) {
    Error e = figures.error();
    e.file = set.value().dirs.front() + "/" + kShardManifestName;
    return ReportError(e);
  }
  Status copied = CopyShardFiles(set.value(), args.out_dir);
  if (!copied.ok()) return ReportError(copied.error());
  Status assembled = assembler->second(first, args.out_dir, figures.value());
  if (!assembled.ok()) return ReportError(assembled.error());
  std::printf("merged %zu shards of `amloc %s` (%d runs) into %s\n", set.value().shards.size(),
              first.command.c_str(), first.runs, args.out_dir.c_str());
  return 0;
}

}  // namespace

CommandRunner AddMergeCommand(CLI::App& app) {
  auto args = std::make_shared<MergeArgs>();
  CLI::App* command = app.add_subcommand("merge",
                                         "Assemble the shards of a sharded experiment or study "
                                         "(--shard K/N) into the outputs of one run");
  command->add_option("--out", args->out_dir, "Output directory")->required();
  command->add_option("shards", args->shard_dirs, "The shard folders, every shard once")
      ->required()
      ->check(CLI::ExistingDirectory);
  return RunWhenChosen(command, args, &RunMerge);
}

}  // namespace amloc::cli
