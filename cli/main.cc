// amloc: active Markov localization on a position probability grid.
#include <CLI/CLI.hpp>
#include <vector>

#include "cli/commands.h"
#include "cli/exit_codes.h"

namespace {

// Puts the exit codes under the --help of `app` and of each of its subcommands.
void AddExitCodesFooter(CLI::App& app) {
  app.footer(amloc::cli::kExitCodesHelp);
  for (CLI::App* sub : app.get_subcommands([](const CLI::App*) { return true; })) {
    AddExitCodesFooter(*sub);
  }
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"amloc: active Markov localization on a dense (x, y, theta) probability grid"};
  app.require_subcommand(1);
  app.option_defaults()->always_capture_default();  // every --help shows the defaults
  app.set_version_flag("--version", "amloc 0.1.0");
  std::vector<amloc::cli::CommandRunner> commands{
      amloc::cli::AddLocalizeCommand(app), amloc::cli::AddModelCommand(app),
      amloc::cli::AddEntropyCommand(app),  amloc::cli::AddExperimentCommand(app),
      amloc::cli::AddSimulateCommand(app), amloc::cli::AddNavigateCommand(app),
      amloc::cli::AddStudyCommand(app),    amloc::cli::AddMergeCommand(app)};
  AddExitCodesFooter(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);  // prints the message (or the help asked for)
    return code == 0 ? amloc::cli::kExitDone : amloc::cli::kExitUsage;
  }
  for (const auto& run : commands) {
    const int code = run();
    if (code >= 0) return code;
  }
  return amloc::cli::kExitFailure;
}
