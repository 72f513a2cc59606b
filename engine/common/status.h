// Error values for recoverable failures: a bad map, a malformed log line, a
// refused grid. Each error names the file, line and field at fault.
#ifndef AMLOC_ENGINE_COMMON_STATUS_H_
#define AMLOC_ENGINE_COMMON_STATUS_H_

#include <functional>
#include <optional>
#include <string>
#include <utility>

namespace amloc {

// What kind of failure an Error is, for callers that react to it (a study keeps
// going past a grid refused for memory; everything else stops the run).
enum class ErrorCode {
  kInvalid,         // bad input: a malformed file or line, a bad option value
  kRefusedMemory,   // the grid would not fit the memory limit; nothing was allocated
  kIo,              // a file or connection could not be read or written
  kInterrupted,     // the run was stopped (a signal, a lost live robot)
};

// What went wrong and where: `file:line: field: message` (parts left empty are
// omitted). `field` is the engine's name for the value at fault (an option field
// such as "xy_res", or a field of a file); the CLI shows an option's flag instead.
// A message names other options in braces ("try {xy_res} 0.2"): ToString shows
// the name, the CLI the flag.
struct Error {
  std::string file;
  int line = 0;  // 1-based; 0 when the error is not tied to a line.
  std::string field;
  std::string message;
  ErrorCode code = ErrorCode::kInvalid;

  // Returns the error as one human-readable line, with `{name}` shown as `name`.
  std::string ToString() const;
  // Returns the message alone, with `{name}` shown as `name`.
  std::string Message() const;
};

// Returns `message` with each `{name}` (lower case and underscores) replaced by show(name).
std::string ReplaceOptionNames(const std::string& message,
                               const std::function<std::string(const std::string&)>& show);

// Returns an error that only carries a message.
Error MakeError(std::string message);
// Returns an error located at `file`, `line` (0 = none) and `field` (may be empty).
Error MakeError(std::string file, int line, std::string field, std::string message);
// Returns `error` with its code set to `code`.
Error WithCode(Error error, ErrorCode code);

// Either a value or an Error. Accessing the wrong alternative is a programming error.
template <typename T>
class Result {
 public:
  Result(T value) : value_(std::move(value)) {}      // NOLINT: implicit by design.
  Result(Error error) : error_(std::move(error)) {}  // NOLINT: implicit by design.

  bool ok() const { return value_.has_value(); }
  const T& value() const& { return *value_; }
  T& value() & { return *value_; }
  T&& value() && { return std::move(*value_); }
  const Error& error() const { return error_; }

 private:
  std::optional<T> value_;
  Error error_;
};

// Success or an Error, for operations without a result value.
class Status {
 public:
  Status() = default;
  Status(Error error) : failed_(true), error_(std::move(error)) {}  // NOLINT: implicit.

  bool ok() const { return !failed_; }
  const Error& error() const { return error_; }

 private:
  bool failed_ = false;
  Error error_;
};

}  // namespace amloc

#endif  // AMLOC_ENGINE_COMMON_STATUS_H_
