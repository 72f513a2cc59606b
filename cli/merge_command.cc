// `amloc merge --out DIR SHARD_DIR…`: the shards of one sharded experiment or
// study assembled into the outputs one unsharded run writes.
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "cli/commands.h"
#include "cli/common_options.h"
#include "cli/experiment_reports.h"
#include "cli/shard_options.h"
#include "engine/app/active_sensing_assembly.h"
#include "engine/app/navigation_assembly.h"
#include "engine/app/sensing_assembly.h"
#include "engine/app/shard.h"

namespace amloc::cli {
namespace {

struct MergeArgs {
  std::string out_dir;
  std::vector<std::string> shard_dirs;
};

int RunMerge(MergeArgs& args) {
  Result<ShardSet> set = ReadShardSet(args.shard_dirs);
  if (!set.ok()) return ReportError(set.error());
  const ShardManifest& first = set.value().shards.front();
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
  if (first.command == kSensingExperimentCommand) {
    Result<SensingExperimentResult> result =
        AssembleSensingExperiment(args.out_dir, first.runs, first.settings, figures.value());
    if (!result.ok()) return ReportError(result.error());
    PrintSensingCurves(result.value(), first.settings.value("steps", 0), first.runs);
  } else if (first.command == kNavigationExperimentCommand) {
    Result<std::map<std::string, PolicyTally>> tallies =
        AssembleNavigationExperiment(args.out_dir, first.runs, first.settings);
    if (!tallies.ok()) return ReportError(tallies.error());
    PrintPolicyTable(tallies.value());
  } else if (first.command == kActiveSensingStudyCommand) {
    Result<ActiveSensingStudyResult> result = AssembleActiveSensingStudy(
        args.out_dir, first.runs, first.settings, figures.value(), [](const std::string& message) {
          std::fprintf(stderr, "amloc: warning: %s\n", message.c_str());
        });
    if (!result.ok()) return ReportError(result.error());
  } else {
    return ReportError(MakeError(args.shard_dirs.front() + "/" + kShardManifestName, 0, "command",
                                 "'" + first.command + "' cannot be merged"));
  }
  std::printf("merged %zu shards of `amloc %s` (%d runs) into %s\n", set.value().shards.size(),
              first.command.c_str(), first.runs, args.out_dir.c_str());
  return 0;
}

}  // namespace

CommandRunner AddMergeCommand(CLI::App& app) {
  auto args = std::make_shared<MergeArgs>();
  CLI::App* command = app.add_subcommand(
      "merge",
      "Assemble the shards of a sharded experiment (--shard K/N) into the outputs of one run");
  command->add_option("--out", args->out_dir, "Output directory")->required();
  command->add_option("shards", args->shard_dirs, "The shard folders, every shard once")
      ->required()
      ->check(CLI::ExistingDirectory);
  return RunWhenChosen(command, args, &RunMerge);
}

}  // namespace amloc::cli
