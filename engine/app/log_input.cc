#include "engine/app/log_input.h"

#include <memory>
#include <utility>

#include "engine/net/tcp_link.h"

namespace amloc {

Result<ScanReader> OpenLogInput(const LogInput& input, SensorKind kind) {
  if (input.connect.empty()) return ScanReader::Open(input.log_path, input.log_format, kind);
  Result<std::unique_ptr<TcpLineSource>> connected =
      ConnectToRobot(input.connect, "connect", input.stall_timeout_s);
  if (!connected.ok()) return connected.error();
  return ScanReader(std::make_unique<LogReader>(std::move(connected).value(), LogFormat::kCarmen),
                    kind);
}

}  // namespace amloc
