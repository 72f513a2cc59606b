// Reads the scans of one sensor kind from a log: its records, assembled into the
// ScanEvents the filter consumes (scan_assembler.h).
#ifndef AMLOC_ENGINE_LOG_SCAN_READER_H_
#define AMLOC_ENGINE_LOG_SCAN_READER_H_

#include <memory>
#include <optional>
#include <string>

#include "engine/common/status.h"
#include "engine/log/log_reader.h"
#include "engine/log/scan_assembler.h"

namespace amloc {

class ScanReader {
 public:
  // Returns a reader of the `kind` scans of the log at `path`.
  static Result<ScanReader> Open(const std::string& path, LogFormat format, SensorKind kind);
  // Returns a reader of the `kind` scans of `log` (a file or a live link).
  ScanReader(std::unique_ptr<LogReader> log, SensorKind kind);

  // Reads records until a scan is complete and returns it; nullopt at the end of
  // the log. A malformed line comes back as its error; reading may go on after it.
  Result<std::optional<ScanEvent>> Next();

  // Returns the counts of lines and records read so far.
  const LogStats& stats() const { return log_->stats(); }
  // Returns why the log's lines ended: an error means it did not end cleanly.
  const Status& source_status() const { return log_->source_status(); }
  // Returns the number of range messages of the other sensor kind that were ignored.
  int ignored_other_kind() const { return assembler_.ignored_other_kind(); }
  // Returns an error once the first kNotALogLines lines were all malformed: the
  // file is neither a CARMEN nor a Wean log, and reading stopped there.
  const Status& format_verdict() const { return verdict_; }

  // Malformed lines without a single record after which a file is no log.
  static constexpr int kNotALogLines = 20;

 private:
  // Returns the verdict that the file is no log, saying `what` showed it.
  Error NotALog(const std::string& what) const;

  std::unique_ptr<LogReader> log_;
  ScanAssembler assembler_;
  bool ended_ = false;
  Status verdict_;
  std::string first_problem_;  // the first malformed line's error
};

// Returns the error of a log at `source` without `kind` scans; when it holds
// `other_kind_scans` of the other kind, the message says so and which {sensor} to use.
Error NoScansError(const std::string& source, SensorKind kind, int other_kind_scans);

// Returns the first `kind` scan of the log at `path`, skipping malformed lines;
// an error when the log cannot be read or has no such scan.
Result<ScanEvent> FirstScan(const std::string& path, LogFormat format, SensorKind kind);

// Returns the kind of the first range scan (laser or sonar) of the log at `path`,
// skipping malformed lines; an error when it has none.
Result<SensorKind> FirstScanKind(const std::string& path, LogFormat format);

// Returns the number of `kind` scans in the log at `path`, skipping malformed lines.
Result<int> CountLogScans(const std::string& path, LogFormat format, SensorKind kind);

}  // namespace amloc

#endif  // AMLOC_ENGINE_LOG_SCAN_READER_H_
