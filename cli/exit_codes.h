// The exit codes of every amloc command, told in --help and the README.
#ifndef AMLOC_CLI_EXIT_CODES_H_
#define AMLOC_CLI_EXIT_CODES_H_

#include "engine/common/status.h"

namespace amloc::cli {

enum ExitCode : int {
  kExitDone = 0,
  kExitFailure = 1,   // a runtime failure: an output that cannot be written, a device
  kExitUsage = 2,     // the command line: an unknown option, a value out of range
  kExitBadInput = 3,  // a map, log or belief that cannot be used; a grid refused for memory
  kExitIncomplete =
      4,  // stopped early (a signal, a lost robot, a truncated log); partial outputs written
};

// The exit codes as the --help footer lists them.
inline constexpr const char* kExitCodesHelp =
    "Exit codes: 0 done; 1 runtime failure (an output, a device); 2 usage error; 3 bad input "
    "(map, log, belief; a grid refused for memory); 4 stopped early, partial outputs written "
    "(signal, lost robot, truncated log).";

// Returns the exit code of a run that ended with `error`.
inline int ExitCodeOf(const Error& error) {
  switch (error.code) {
    case ErrorCode::kInvalid:
    case ErrorCode::kRefusedMemory:
      return kExitBadInput;
    case ErrorCode::kInterrupted:
      return kExitIncomplete;
    case ErrorCode::kIo:
      return kExitFailure;
  }
  return kExitFailure;
}

}  // namespace amloc::cli

#endif  // AMLOC_CLI_EXIT_CODES_H_
