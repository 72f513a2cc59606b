#include "engine/app/log_input.h"

#include <memory>
#include <utility>

#include "engine/net/tcp_link.h"

namespace amloc {

Result<ScanReader> OpenLogInput(const LogInput& input, SensorKind kind,
                                std::shared_ptr<LinkGaps> gaps) {
  if (input.connect.empty()) return ScanReader::Open(input.log_path, input.log_format, kind);
  if (input.reconnect_s <= 0) {
    Result<std::unique_ptr<TcpLineSource>> connected =
        ConnectToRobot(input.connect, "connect", input.stall_timeout_s);
    if (!connected.ok()) return connected.error();
    return ScanReader(std::make_unique<LogReader>(std::move(connected).value(), LogFormat::kCarmen),
                      kind);
  }
  Result<HostPort> address = ParseHostPort(input.connect, "connect");
  if (!address.ok()) return address.error();
  LinkTimeouts timeouts;
  timeouts.stall_s = input.stall_timeout_s;
  Result<std::unique_ptr<ReconnectingSource>> connected =
      ReconnectingSource::Connect(address.value(), timeouts, input.reconnect_s,
                                  gaps ? std::move(gaps) : std::make_shared<LinkGaps>());
  if (!connected.ok()) return connected.error();
  return ScanReader(std::make_unique<LogReader>(std::move(connected).value(), LogFormat::kCarmen),
                    kind);
}

}  // namespace amloc
