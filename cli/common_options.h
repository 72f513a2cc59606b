// Command-line options shared by the commands that compute: map and grid,
// sensor and its model, motion noise, backend and threads.
#ifndef AMLOC_CLI_COMMON_OPTIONS_H_
#define AMLOC_CLI_COMMON_OPTIONS_H_

#include <CLI/CLI.hpp>
#include <string>
#include <vector>

#include "engine/entropy/beam_selector.h"
#include "engine/entropy/expected_entropy.h"
#include "engine/eval/localization_metrics.h"
#include "engine/io/figure.h"
#include "engine/world/world.h"

namespace amloc::cli {

// Option values as typed, converted into WorldOptions by Resolve.
struct CommonOptions {
  std::string sensor = "laser";
  std::string backend = "auto";
  double memory_limit_gb = 0;
};

// Which range sensors a command can use.
enum class SensorChoice {
  kSonarOrLaser,  // --sensor sonar|laser, laser by default
  kFromLog,       // --sensor auto|sonar|laser, auto (the log's first scan) by default
  kSonarOnly,     // no --sensor: the simulated B21 ring
  kFromBelief,    // --sensor auto|sonar|laser, auto (as the belief's sidecar records) by default
};

// Adds --map, --xy-res, --angles, --sensor, --beams, model and noise parameters,
// --backend, --threads and --memory-limit-gb to `command`, bound to `options`
// (the textual ones through `raw`, resolved once the command line is parsed).
// With kSonarOnly (the simulated B21 ring) the laser options are left out.
void AddCommonOptions(CLI::App& command, WorldOptions& options, CommonOptions& raw,
                      SensorChoice sensors = SensorChoice::kSonarOrLaser);

// Adds `flag`, one of the names in the engine's table `names`, converted straight
// into `value` (whose value before parsing is the default shown).
template <typename Enum, std::size_t N>
CLI::Option* AddChoice(CLI::App& command, const std::string& flag, Enum& value,
                       const EnumName<Enum> (&names)[N], const std::string& help) {
  std::vector<std::string> choices;
  for (const EnumName<Enum>& entry : names) choices.push_back(entry.name);
  return command
      .add_option_function<std::string>(
          flag,
          [&value, &names](const std::string& name) { value = ParseName(name, names, "").value(); },
          help)
      ->check(CLI::IsMember(choices))
      ->default_str(NameOf(value, names));
}

// Adds --figure-format (png, pdf or svg) bound to `format`.
void AddFigureFormatOption(CLI::App& command, FigureFormat& format);

// Adds --tolerance-xy and --tolerance-theta: what counts as localized.
void AddToleranceOptions(CLI::App& command, Tolerance& tolerance);

// Adds --format (auto, carmen or wean) bound to `format`.
void AddLogFormatOption(CLI::App& command, std::string& format);
// Returns the log format named by --format.
LogFormat LogFormatOf(const std::string& format);

// With --sensor auto, sets options.sensor to the kind of the first scan of the log
// at `log_path` and, unless `quiet`, says so on stderr. A log without scans keeps
// the default (laser): the run reports it. A log that is not a regular file (a
// pipe) is refused: it can be read only once.
Status ResolveSensorFromLog(const CommonOptions& raw, const std::string& log_path, LogFormat format,
                            bool quiet, WorldOptions& options);

// Prints "amloc: error: …" on stderr and returns its exit code (cli/exit_codes.h).
int ReportError(const Error& error);

}  // namespace amloc::cli

#endif  // AMLOC_CLI_COMMON_OPTIONS_H_
