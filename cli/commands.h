// The amloc subcommands: each registers its options on the parent app and
// returns a runner to call after parsing.
#ifndef AMLOC_CLI_COMMANDS_H_
#define AMLOC_CLI_COMMANDS_H_

#include <functional>

#include <CLI/CLI.hpp>

namespace amloc::cli {

using CommandRunner = std::function<int()>;

// `amloc localize`: passive global localization over a log.
CommandRunner AddLocalizeCommand(CLI::App& app);
// `amloc model`: export D, M and the geometry.
CommandRunner AddModelCommand(CLI::App& app);

}  // namespace amloc::cli

#endif  // AMLOC_CLI_COMMANDS_H_
