// Internal to the log readers: one parser per log format, working on a line
// already split into fields (fields[0] is the message name).
#ifndef AMLOC_ENGINE_LOG_LOG_PARSERS_H_
#define AMLOC_ENGINE_LOG_LOG_PARSERS_H_

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "engine/common/status.h"
#include "engine/log/log_reader.h"
#include "engine/log/log_record.h"

namespace amloc {

// Returns the record of a CARMEN message line; nullopt (counted in
// stats.skipped_by_type) for message types that are not read, RLASER included.
Result<std::optional<LogRecord>> ParseCarmenFields(const std::vector<std::string_view>& fields,
                                                   const std::string& source_name, int line_number,
                                                   LogStats& stats);

// Returns the record of a CMU Wean Hall line (`O` or `L`, cm converted to m);
// nullopt (counted in stats.skipped_by_type) for any other first field.
Result<std::optional<LogRecord>> ParseWeanFields(const std::vector<std::string_view>& fields,
                                                 const std::string& source_name, int line_number,
                                                 LogStats& stats);

// Returns true if a message named `name` marks a CMU Wean Hall log (`O` or `L`).
inline bool IsWeanMessageName(std::string_view name) { return name == "O" || name == "L"; }

}  // namespace amloc

#endif  // AMLOC_ENGINE_LOG_LOG_PARSERS_H_
