// Reading robot logs line by line: CARMEN text logs and the CMU Wean Hall format,
// plain or gzip-compressed.
#ifndef AMLOC_ENGINE_LOG_LOG_READER_H_
#define AMLOC_ENGINE_LOG_LOG_READER_H_

#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>

#include "engine/common/status.h"
#include "engine/log/log_record.h"

namespace amloc {

enum class LogFormat { kAuto, kCarmen, kWean };

// Counts of what a reader has seen so far.
struct LogStats {
  std::int64_t lines = 0;      // lines read, blank and comment lines included
  std::int64_t records = 0;    // records returned
  std::int64_t malformed = 0;  // lines returned as errors
  std::map<std::string, std::int64_t> skipped_by_type;  // unknown message types
};

// A source of text lines (a file, a gzip file, a socket).
class LineSource {
 public:
  virtual ~LineSource() = default;
  // Returns the next line without its end-of-line, or nullopt at the end.
  virtual std::optional<std::string> NextLine() = 0;
  // Returns a name for messages (the file path, or host:port).
  virtual const std::string& name() const = 0;
  // Returns why the lines ended: ok while they last and after a clean end; an
  // error naming the line for a read failure, a truncated gzip stream, an
  // over-long line or a lost peer.
  const Status& status() const { return status_; }

 protected:
  Status status_;
};

// Lines longer than this end a file's lines with an error (a log line is a few KB).
constexpr std::size_t kMaxLogLineBytes = 1 << 20;

// Returns a line source reading `path`; gzip files are detected by their magic
// bytes. Lines longer than `max_line_bytes` end the source with an error.
Result<std::unique_ptr<LineSource>> OpenLineSource(const std::string& path,
                                                   std::size_t max_line_bytes = kMaxLogLineBytes);

// Parses one line of a log into a record. Returns nullopt (and counts the line in
// `stats`) for blank lines, comments and unknown message types; returns an error
// naming `source_name`, `line_number` and the field for a malformed line.
Result<std::optional<LogRecord>> ParseLogLine(const std::string& line, LogFormat format,
                                              const std::string& source_name, int line_number,
                                              LogStats& stats);

// Reads records from a line source, one at a time.
class LogReader {
 public:
  // Returns a reader of `path`; kAuto decides the format from the first message line.
  static Result<std::unique_ptr<LogReader>> Open(const std::string& path,
                                                 LogFormat format = LogFormat::kAuto);
  // Returns a reader of an already-open line source.
  LogReader(std::unique_ptr<LineSource> source, LogFormat format);

  // Returns the next record, nullopt at the end, or the error of a malformed line
  // (that line is consumed, so the caller may count it and read on).
  Result<std::optional<LogRecord>> Next();
  const LogStats& stats() const { return stats_; }
  const std::string& name() const { return source_->name(); }
  // Returns why the source's lines ended (LineSource::status): after Next() has
  // returned nullopt, an error means the log did not end cleanly.
  const Status& source_status() const { return source_->status(); }

 private:
  std::unique_ptr<LineSource> source_;
  LogFormat format_;
  LogStats stats_;
  int line_number_ = 0;
};

}  // namespace amloc

#endif  // AMLOC_ENGINE_LOG_LOG_READER_H_
