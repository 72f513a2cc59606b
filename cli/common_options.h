// Command-line options shared by the commands that compute: map and grid,
// sensor and its model, motion noise, backend and threads.
#ifndef AMLOC_CLI_COMMON_OPTIONS_H_
#define AMLOC_CLI_COMMON_OPTIONS_H_

#include <CLI/CLI.hpp>
#include <string>

#include "engine/world/world.h"

namespace amloc::cli {

// Option values as typed, converted into WorldOptions by Resolve.
struct CommonOptions {
  std::string sensor = "laser";
  std::string backend = "auto";
  double memory_limit_gb = 0;
};

// Which range sensors a command can use.
enum class SensorChoice { kSonarOrLaser, kSonarOnly };

// Adds --map, --xy-res, --angles, --sensor, --beams, model and noise parameters,
// --backend, --threads and --memory-limit-gb to `command`, bound to `options`.
// With kSonarOnly (the simulated B21 ring) the laser options are left out.
void AddCommonOptions(CLI::App& command, WorldOptions& options, CommonOptions& raw,
                      SensorChoice sensors = SensorChoice::kSonarOrLaser);

// Copies the textual choices into `options`; returns an error for a bad choice.
Status Resolve(const CommonOptions& raw, WorldOptions& options);

// Prints "amloc: error: …" on stderr and returns the exit code 1.
int ReportError(const Error& error);

}  // namespace amloc::cli

#endif  // AMLOC_CLI_COMMON_OPTIONS_H_
