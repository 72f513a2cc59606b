// Where a run's scans come from: a log file, or a live robot over TCP.
#ifndef AMLOC_ENGINE_APP_LOG_INPUT_H_
#define AMLOC_ENGINE_APP_LOG_INPUT_H_

#include <memory>
#include <string>

#include "engine/common/status.h"
#include "engine/log/log_reader.h"
#include "engine/log/scan_reader.h"
#include "engine/net/reconnecting_source.h"

namespace amloc {

// Where the scans come from: a log file, or a live robot.
struct LogInput {
  std::string log_path;
  // A live robot's HOST:PORT (docs/protocol.md); when set it replaces log_path.
  std::string connect;
  double stall_timeout_s = 10;  // live robot: silent this long counts as lost
  double reconnect_s = 0;       // live robot: a lost link is connected again for this long
  LogFormat log_format = LogFormat::kAuto;
  bool strict = false;  // stop at the first malformed line
  int max_steps = 0;    // 0 = the whole log

  // Returns what the run reads: the live robot's address or the log file.
  const std::string& source() const { return connect.empty() ? log_path : connect; }
};

// Returns the `kind` scans of the live robot at input.connect, or of the log file.
// With input.reconnect_s a lost robot is connected again (reconnecting_source.h),
// its drops counted in `gaps` when given.
Result<ScanReader> OpenLogInput(const LogInput& input, SensorKind kind,
                                std::shared_ptr<LinkGaps> gaps = nullptr);

}  // namespace amloc

#endif  // AMLOC_ENGINE_APP_LOG_INPUT_H_
