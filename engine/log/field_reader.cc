#include "engine/log/field_reader.h"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <system_error>

namespace amloc {
namespace {

bool IsFieldSeparator(char c) {
  return c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\v' || c == '\f';
}

}  // namespace

std::vector<std::string_view> SplitFields(std::string_view line) {
  std::vector<std::string_view> fields;
  std::size_t i = 0;
  const std::size_t n = line.size();
  while (i < n) {
    while (i < n && IsFieldSeparator(line[i])) ++i;
    if (i == n) break;
    const std::size_t start = i;
    while (i < n && !IsFieldSeparator(line[i])) ++i;
    fields.push_back(line.substr(start, i - start));
  }
  return fields;
}

std::optional<std::string> FindBinaryByte(std::string_view line, bool allow_high_bytes) {
  for (std::size_t i = 0; i < line.size(); ++i) {
    const auto byte = static_cast<unsigned char>(line[i]);
    const bool control = (byte < 0x20 && byte != '\t' && byte != '\r') || byte == 0x7f;
    if (control || (byte >= 0x80 && !allow_high_bytes)) {
      char text[64];
      std::snprintf(text, sizeof(text), "binary data (byte 0x%02x at column %zu)", byte, i + 1);
      return std::string(text);
    }
  }
  return std::nullopt;
}

std::optional<double> ParseDouble(std::string_view token) {
  if (token.empty()) return std::nullopt;
  const char* begin = token.data();
  const char* end = begin + token.size();
  if (*begin == '+') {  // from_chars refuses a leading '+', strtod accepts it
    ++begin;
    if (begin == end || *begin == '-') return std::nullopt;
  }
  double value = 0;
  const auto [ptr, ec] = std::from_chars(begin, end, value);
  if (ptr != end) return std::nullopt;
  if (ec == std::errc::result_out_of_range) {
    // Keep what strtod makes of it (±HUGE_VAL, or a tiny value / 0).
    const std::string copy(token);
    return std::strtod(copy.c_str(), nullptr);
  }
  if (ec != std::errc()) return std::nullopt;
  return value;
}

std::optional<std::int64_t> ParseInteger(std::string_view token) {
  if (token.empty()) return std::nullopt;
  const char* begin = token.data();
  const char* end = begin + token.size();
  if (*begin == '+') {
    ++begin;
    if (begin == end || *begin == '-') return std::nullopt;
  }
  std::int64_t value = 0;
  const auto [ptr, ec] = std::from_chars(begin, end, value);
  if (ec != std::errc() || ptr != end) return std::nullopt;
  return value;
}

std::string FieldName::ToString() const {
  std::string out;
  out.reserve(prefix.size() + base.size() + 8);
  out.append(prefix);
  out.append(base);
  if (index >= 0) out += std::to_string(index);
  return out;
}

FieldReader::FieldReader(const std::vector<std::string_view>& fields,
                         const std::string& source_name, int line_number)
    : fields_(fields), source_name_(source_name), line_number_(line_number) {}

void FieldReader::Fail(const FieldName& field, std::string message) {
  if (error_) return;
  std::string name(fields_.empty() ? std::string_view() : fields_[0]);
  const std::string field_text = field.ToString();
  if (!field_text.empty()) name += " " + field_text;
  error_ = MakeError(source_name_, line_number_, std::move(name), std::move(message));
}

std::optional<std::string_view> FieldReader::Take(const FieldName& field) {
  if (error_) return std::nullopt;
  if (next_ >= fields_.size()) {
    Fail(field,
         "missing field (the line ends after " + std::to_string(fields_.size()) + " fields)");
    return std::nullopt;
  }
  return fields_[next_++];
}

namespace {

// Returns `token` quoted for a message, shortened when long.
std::string Quote(std::string_view token) {
  constexpr std::size_t kMaxShown = 40;
  std::string out = "'";
  out.append(token.substr(0, kMaxShown));
  if (token.size() > kMaxShown) out += "...";
  out += "'";
  return out;
}

}  // namespace

double FieldReader::Number(const FieldName& field) {
  const auto token = Take(field);
  if (!token) return std::nan("");
  const auto value = ParseDouble(*token);
  if (!value) {
    Fail(field, "not a number: " + Quote(*token));
    return std::nan("");
  }
  return *value;
}

double FieldReader::FiniteNumber(const FieldName& field) {
  const double value = Number(field);
  if (error_) return 0;
  if (!std::isfinite(value)) {
    Fail(field, "must be finite, got " + Quote(fields_[next_ - 1]));
    return 0;
  }
  return value;
}

Pose2 FieldReader::FinitePose(std::string_view prefix, std::int64_t index) {
  Pose2 pose;
  pose.x = FiniteNumber(FieldName(prefix, "x", index));
  pose.y = FiniteNumber(FieldName(prefix, "y", index));
  pose.theta = FiniteNumber(FieldName(prefix, "theta", index));
  return pose;
}

std::int64_t FieldReader::Count(const FieldName& field, std::int64_t per_item,
                                std::int64_t fixed_after) {
  const auto token = Take(field);
  if (!token) return 0;
  const auto value = ParseInteger(*token);
  if (!value) {
    Fail(field, "not an integer: " + Quote(*token));
    return 0;
  }
  if (*value < 0) {
    Fail(field, "negative count " + std::to_string(*value));
    return 0;
  }
  if (*value > kMaxReadingsPerMessage) {
    Fail(field, "count " + std::to_string(*value) + " is larger than the limit of " +
                    std::to_string(kMaxReadingsPerMessage));
    return 0;
  }
  const auto left = static_cast<std::int64_t>(remaining());
  const std::int64_t needed = *value * per_item + fixed_after;
  if (needed > left) {
    Fail(field, "count " + std::to_string(*value) + " needs " + std::to_string(needed) +
                    " more fields but only " + std::to_string(left) + " follow");
    return 0;
  }
  return *value;
}

std::string_view FieldReader::Text(const FieldName& field) {
  const auto token = Take(field);
  return token ? *token : std::string_view();
}

double FieldReader::CarmenTimestamp() {
  if (error_ || remaining() == 0) return 0;
  const double timestamp = FiniteNumber("ipc_timestamp");
  if (error_) error_->message += " (a count in the message may be wrong)";
  // `host logger_timestamp` follow; they are not used.
  if (remaining() > 2) {
    Fail("", "expected " + std::to_string(next_ + 2) + " fields at most, found " +
                 std::to_string(fields_.size()) + " (a count in the message may be wrong)");
  }
  return timestamp;
}

void FieldReader::ExpectEnd() {
  if (error_ || remaining() == 0) return;
  Fail("",
       "expected " + std::to_string(next_) + " fields, found " + std::to_string(fields_.size()));
}

}  // namespace amloc
