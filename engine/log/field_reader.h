// Internal to the log readers: splitting a log line into whitespace-separated
// fields and reading them as numbers, with the first failure kept as an Error
// naming the source, line and field.
#ifndef AMLOC_ENGINE_LOG_FIELD_READER_H_
#define AMLOC_ENGINE_LOG_FIELD_READER_H_

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "engine/common/pose.h"
#include "engine/common/status.h"

namespace amloc {

// The most readings (beams, sonars, remission values) one message may declare.
inline constexpr std::int64_t kMaxReadingsPerMessage = 100000;

// Returns the whitespace-separated fields of `line` (space, tab, CR, LF, VT, FF).
std::vector<std::string_view> SplitFields(std::string_view line);

// Returns the first control or binary byte of `line` (tab and CR are fine) as an
// error message, or nullopt when the line is text. Bytes >= 0x80 count as binary
// unless `allow_high_bytes` (comments may be UTF-8).
std::optional<std::string> FindBinaryByte(std::string_view line, bool allow_high_bytes);

// Returns the number in `token` if the whole token is a decimal floating-point
// number (nan and inf included; out-of-range values become ±inf or 0 as strtod
// gives them), nullopt otherwise.
std::optional<double> ParseDouble(std::string_view token);

// Returns the integer in `token` if the whole token is a decimal integer.
std::optional<std::int64_t> ParseInteger(std::string_view token);

// The name of a field for error messages: `prefix` `base` `index` ("odom_x",
// "r17", "x3"); built into a string only when an error is reported.
struct FieldName {
  FieldName(const char* b) : base(b) {}       // NOLINT: implicit by design.
  FieldName(std::string_view b) : base(b) {}  // NOLINT: implicit by design.
  FieldName(std::string_view b, std::int64_t i) : base(b), index(i) {}
  FieldName(std::string_view p, std::string_view b, std::int64_t i)
      : prefix(p), base(b), index(i) {}
  // Returns the name as text.
  std::string ToString() const;

  std::string_view prefix;
  std::string_view base;
  std::int64_t index = -1;  // 1-based; -1 when the field has no index
};

// Reads the fields of one message in order. After the first failure every read
// returns a placeholder and error() keeps that first failure, so a parser reads
// all its fields and checks failed() once.
class FieldReader {
 public:
  // `fields` must outlive the reader; fields[0] is the message name.
  FieldReader(const std::vector<std::string_view>& fields, const std::string& source_name,
              int line_number);

  // Returns the next field as a number (NaN and inf are kept).
  double Number(const FieldName& field);
  // Returns the next field as a finite number; NaN and inf are errors.
  double FiniteNumber(const FieldName& field);
  // Returns the next three fields as a finite pose named `prefix`x, `prefix`y and
  // `prefix`theta (each followed by `index` when it is not -1).
  Pose2 FinitePose(std::string_view prefix, std::int64_t index = -1);
  // Returns the next field as a count in [0, kMaxReadingsPerMessage] for which at
  // least `per_item` × count + `fixed_after` fields remain; 0 after a failure.
  std::int64_t Count(const FieldName& field, std::int64_t per_item, std::int64_t fixed_after);
  // Returns the next field as text.
  std::string_view Text(const FieldName& field);
  // Returns the CARMEN trailer `ipc_timestamp host logger_timestamp`: the ipc
  // timestamp, 0 when the line ends before it. More than three trailing fields
  // are an error (they mean a count in the message is wrong).
  double CarmenTimestamp();
  // Records an error unless the line has exactly as many fields as were read.
  void ExpectEnd();

  // Returns how many fields are left to read.
  std::size_t remaining() const { return fields_.size() - next_; }
  bool failed() const { return error_.has_value(); }
  // Returns the first failure; only valid when failed().
  const Error& error() const { return *error_; }
  // Records `message` about `field` (prefixed with the message name) unless a
  // failure is already recorded.
  void Fail(const FieldName& field, std::string message);

 private:
  // Returns the next field, or nullopt (recording a "missing" error) if none is left.
  std::optional<std::string_view> Take(const FieldName& field);

  const std::vector<std::string_view>& fields_;
  const std::string& source_name_;
  int line_number_;
  std::size_t next_ = 1;
  std::optional<Error> error_;
};

}  // namespace amloc

#endif  // AMLOC_ENGINE_LOG_FIELD_READER_H_
