// The one place that knows how the engine's option fields are spelled on the
// command line: errors from the engine name a field ("xy_res"), the user sees
// the flag ("--xy-res").
#ifndef AMLOC_CLI_FLAG_NAMES_H_
#define AMLOC_CLI_FLAG_NAMES_H_

#include <string>

#include "engine/common/status.h"

namespace amloc::cli {

// Returns the flag for the engine option field `field` ("--xy-res" for "xy_res"),
// or `field` itself when it is not an option (a field of a file, say).
std::string FlagForField(const std::string& field);

// Returns `error` with its field, and the `{name}`s of its message, shown as flags.
Error WithFlagNames(Error error);

}  // namespace amloc::cli

#endif  // AMLOC_CLI_FLAG_NAMES_H_
