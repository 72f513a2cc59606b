// Where a run's scans come from: a log file, or a live robot over TCP.
#ifndef AMLOC_ENGINE_APP_LOG_INPUT_H_
#define AMLOC_ENGINE_APP_LOG_INPUT_H_

#include <string>

#include "engine/common/status.h"
#include "engine/log/log_reader.h"
#include "engine/log/scan_reader.h"

namespace amloc {

// Where the scans come from: a log file, or a live robot.
struct LogInput {
  std::string log_path;
  // A live robot's HOST:PORT (docs/protocol.md); when set it replaces log_path.
  std::string connect;
  double stall_timeout_s = 10;  // live robot: silent this long counts as lost
  LogFormat log_format = LogFormat::kAuto;
  bool strict = false;  // stop at the first malformed line
  int max_steps = 0;    // 0 = the whole log

  // Returns what the run reads: the live robot's address or the log file.
  const std::string& source() const { return connect.empty() ? log_path : connect; }
};

// Returns the `kind` scans of the live robot at input.connect, or of the log file.
Result<ScanReader> OpenLogInput(const LogInput& input, SensorKind kind);

}  // namespace amloc

#endif  // AMLOC_ENGINE_APP_LOG_INPUT_H_
