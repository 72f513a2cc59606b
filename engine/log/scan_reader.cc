#include "engine/log/scan_reader.h"

#include <utility>

namespace amloc {

Result<ScanReader> ScanReader::Open(const std::string& path, LogFormat format, SensorKind kind) {
  Result<std::unique_ptr<LogReader>> log = LogReader::Open(path, format);
  if (!log.ok()) return log.error();
  return ScanReader(std::move(log).value(), kind);
}

ScanReader::ScanReader(std::unique_ptr<LogReader> log, SensorKind kind)
    : log_(std::move(log)), assembler_(kind) {}

Error ScanReader::NotALog(const std::string& what) const {
  return MakeError(
      log_->name(), 0, "log",
      "neither a CARMEN nor a CMU Wean log: " + what + " (first: " + first_problem_ + ")");
}

Result<std::optional<ScanEvent>> ScanReader::Next() {
  while (!ended_) {
    Result<std::optional<LogRecord>> record = log_->Next();
    if (!record.ok()) {
      const LogStats& counts = log_->stats();
      if (first_problem_.empty()) {
        first_problem_ =
            "line " + std::to_string(record.error().line) + ", " + record.error().Message();
      }
      if (counts.records == 0 && counts.malformed >= kNotALogLines) {
        verdict_ = NotALog("no record in its first " + std::to_string(kNotALogLines) +
                           " malformed lines, reading stopped");
        ended_ = true;
      }
      return record.error();
    }
    if (!record.value()) {
      ended_ = true;
      const LogStats& counts = log_->stats();
      if (counts.records == 0 && counts.malformed > 0) {
        verdict_ = NotALog("it has no record, only " + std::to_string(counts.malformed) +
                           " malformed lines");
      }
      return assembler_.Finish();
    }
    if (std::optional<ScanEvent> scan = assembler_.Add(*record.value())) return scan;
  }
  return std::optional<ScanEvent>();
}

Error NoScansError(const std::string& source, SensorKind kind, int other_kind_scans) {
  std::string message = "no " + SensorKindName(kind) + " scans in the log";
  if (other_kind_scans > 0) {
    const std::string other =
        SensorKindName(kind == SensorKind::kSonar ? SensorKind::kLaser : SensorKind::kSonar);
    message += "; it has " + std::to_string(other_kind_scans) + " " + other +
               " scans: try {sensor} " + other;
  }
  return MakeError(source, 0, "sensor", message);
}

Result<ScanEvent> FirstScan(const std::string& path, LogFormat format, SensorKind kind) {
  Result<ScanReader> reader = ScanReader::Open(path, format, kind);
  if (!reader.ok()) return reader.error();
  while (true) {
    Result<std::optional<ScanEvent>> scan = reader.value().Next();
    if (!scan.ok()) continue;
    if (scan.value()) return std::move(*scan.value());
    break;
  }
  if (!reader.value().format_verdict().ok()) return reader.value().format_verdict().error();
  if (!reader.value().source_status().ok()) return reader.value().source_status().error();
  return NoScansError(path, kind, reader.value().ignored_other_kind());
}

Result<SensorKind> FirstScanKind(const std::string& path, LogFormat format) {
  Result<std::unique_ptr<LogReader>> log = LogReader::Open(path, format);
  if (!log.ok()) return log.error();
  while (true) {
    Result<std::optional<LogRecord>> record = log.value()->Next();
    if (!record.ok()) continue;
    if (!record.value()) break;
    if (std::holds_alternative<LaserRecord>(*record.value())) return SensorKind::kLaser;
    if (std::holds_alternative<SonarRecord>(*record.value())) return SensorKind::kSonar;
  }
  if (!log.value()->source_status().ok()) return log.value()->source_status().error();
  return MakeError(path, 0, "", "no laser or sonar scans in the log");
}

Result<int> CountLogScans(const std::string& path, LogFormat format, SensorKind kind) {
  Result<ScanReader> reader = ScanReader::Open(path, format, kind);
  if (!reader.ok()) return reader.error();
  int scans = 0;
  while (true) {
    Result<std::optional<ScanEvent>> scan = reader.value().Next();
    if (!scan.ok()) continue;
    if (!scan.value()) break;
    ++scans;
  }
  if (!reader.value().source_status().ok()) return reader.value().source_status().error();
  return scans;
}

}  // namespace amloc
