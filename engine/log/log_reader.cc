// Dispatch of log lines to the format parsers, and the record-by-record reader.
// ParseLogLine leaves stats.lines/records/malformed to the caller (LogReader
// counts them); it only counts skipped message types.
#include "engine/log/log_reader.h"

#include <cctype>
#include <string_view>
#include <utility>
#include <vector>

#include "engine/log/field_reader.h"
#include "engine/log/log_parsers.h"

namespace amloc {
namespace {

// Returns the position of the first character that is not a space or tab.
std::size_t FirstNonBlank(std::string_view line) {
  std::size_t i = 0;
  while (i < line.size() && (line[i] == ' ' || line[i] == '\t' || line[i] == '\r')) ++i;
  return i;
}

// Returns true if `name` can be a message name: a letter or '_', then letters,
// digits and '_'.
bool IsMessageName(std::string_view name) {
  if (name.empty()) return false;
  const auto first = static_cast<unsigned char>(name[0]);
  if (!std::isalpha(first) && first != '_') return false;
  for (const char c : name) {
    const auto byte = static_cast<unsigned char>(c);
    if (!std::isalnum(byte) && byte != '_') return false;
  }
  return true;
}

// Returns the format a message line marks (kAuto for blank and comment lines).
LogFormat DetectFormat(std::string_view line) {
  const std::size_t start = FirstNonBlank(line);
  if (start == line.size() || line[start] == '#') return LogFormat::kAuto;
  std::size_t end = start;
  while (end < line.size() && line[end] != ' ' && line[end] != '\t') ++end;
  return IsWeanMessageName(line.substr(start, end - start)) ? LogFormat::kWean : LogFormat::kCarmen;
}

}  // namespace

Result<std::optional<LogRecord>> ParseLogLine(const std::string& line, LogFormat format,
                                              const std::string& source_name, int line_number,
                                              LogStats& stats) {
  const std::string_view text(line);
  const std::size_t start = FirstNonBlank(text);
  const bool comment = start < text.size() && text[start] == '#';
  if (auto binary = FindBinaryByte(text, /*allow_high_bytes=*/comment)) {
    return MakeError(source_name, line_number, "line", std::move(*binary));
  }
  if (comment) return std::optional<LogRecord>();
  const std::vector<std::string_view> fields = SplitFields(text);
  if (fields.empty()) return std::optional<LogRecord>();
  if (!IsMessageName(fields[0])) {
    std::string shown(fields[0].substr(0, 40));
    return MakeError(source_name, line_number, "message name",
                     "not a message name: '" + shown + "'");
  }
  if (format == LogFormat::kAuto) format = DetectFormat(text);
  if (format == LogFormat::kWean) {
    return ParseWeanFields(fields, source_name, line_number, stats);
  }
  return ParseCarmenFields(fields, source_name, line_number, stats);
}

Result<std::unique_ptr<LogReader>> LogReader::Open(const std::string& path, LogFormat format) {
  auto source = OpenLineSource(path);
  if (!source.ok()) return source.error();
  return std::make_unique<LogReader>(std::move(source).value(), format);
}

LogReader::LogReader(std::unique_ptr<LineSource> source, LogFormat format)
    : source_(std::move(source)), format_(format) {}

Result<std::optional<LogRecord>> LogReader::Next() {
  while (true) {
    std::optional<std::string> line = source_->NextLine();
    if (!line) return std::optional<LogRecord>();
    ++line_number_;
    ++stats_.lines;
    // kAuto: the first well-formed message line fixes the format for the rest of the log.
    const LogFormat format = format_ == LogFormat::kAuto ? DetectFormat(*line) : format_;
    auto parsed = ParseLogLine(*line, format, source_->name(), line_number_, stats_);
    if (!parsed.ok()) {
      ++stats_.malformed;
      return parsed.error();
    }
    format_ = format;
    if (parsed.value()) {
      ++stats_.records;
      return parsed;
    }
  }
}

}  // namespace amloc
