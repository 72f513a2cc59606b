// The amloc subcommands: each registers its options on the parent app and
// returns a runner to call after parsing.
#ifndef AMLOC_CLI_COMMANDS_H_
#define AMLOC_CLI_COMMANDS_H_

#include <CLI/CLI.hpp>
#include <functional>
#include <memory>

namespace amloc::cli {

// Runs the chosen command and returns its exit code; -1 when it was not chosen.
using CommandRunner = std::function<int()>;

// Returns the runner of `command`: run(*args) once it was chosen on the command line.
template <typename Args>
CommandRunner RunWhenChosen(const CLI::App* command, std::shared_ptr<Args> args,
                            int (*run)(Args&)) {
  return [command, args, run]() -> int { return *command ? run(*args) : -1; };
}

// `amloc localize`: passive global localization over a log.
CommandRunner AddLocalizeCommand(CLI::App& app);
// `amloc model`: export D, M and the geometry.
CommandRunner AddModelCommand(CLI::App& app);
// `amloc entropy`: expected entropy of each sensor from a saved belief.
CommandRunner AddEntropyCommand(CLI::App& app);
// `amloc experiment …`: the paper's experiments.
CommandRunner AddExperimentCommand(CLI::App& app);
// `amloc simulate`: a simulated robot writing a log or serving a live stream.
CommandRunner AddSimulateCommand(CLI::App& app);
// `amloc navigate`: one closed-loop active-navigation run against the simulator.
CommandRunner AddNavigateCommand(CLI::App& app);
// `amloc experiment active-navigation` under the `experiment` command.
CommandRunner AddNavigationExperimentCommand(CLI::App& experiment);
// `amloc merge`: the shards of a sharded experiment assembled into its outputs.
CommandRunner AddMergeCommand(CLI::App& app);
// `amloc study …`: resolution, active-sensing and kidnapped-robot studies over logs.
CommandRunner AddStudyCommand(CLI::App& app);
// `amloc study representations` under the `study` command.
CommandRunner AddRepresentationsStudy(CLI::App& study);

}  // namespace amloc::cli

#endif  // AMLOC_CLI_COMMANDS_H_
