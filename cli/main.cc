// amloc: active Markov localization on a position probability grid.
#include <CLI/CLI.hpp>
#include <vector>

#include "cli/commands.h"

int main(int argc, char** argv) {
  CLI::App app{"amloc: active Markov localization on a dense (x, y, theta) probability grid"};
  app.require_subcommand(1);
  app.option_defaults()->always_capture_default();  // every --help shows the defaults
  app.set_version_flag("--version", "amloc 0.1.0");
  std::vector<amloc::cli::CommandRunner> commands{
      amloc::cli::AddLocalizeCommand(app), amloc::cli::AddModelCommand(app),
      amloc::cli::AddEntropyCommand(app),  amloc::cli::AddExperimentCommand(app),
      amloc::cli::AddSimulateCommand(app), amloc::cli::AddNavigateCommand(app),
      amloc::cli::AddStudyCommand(app)};
  CLI11_PARSE(app, argc, argv);
  for (const auto& run : commands) {
    const int code = run();
    if (code >= 0) return code;
  }
  return 1;
}
