#include "engine/net/reconnecting_source.h"

#include <algorithm>
#include <chrono>
#include <thread>
#include <utility>

#include "engine/common/stopwatch.h"
#include "engine/net/interrupt.h"

namespace amloc {

Result<std::unique_ptr<ReconnectingSource>> ReconnectingSource::Connect(
    const HostPort& address, const LinkTimeouts& timeouts, double window_s,
    std::shared_ptr<LinkGaps> gaps) {
  Result<std::unique_ptr<TcpLineSource>> link = TcpLineSource::Connect(address, timeouts);
  if (!link.ok()) return link.error();
  return std::unique_ptr<ReconnectingSource>(new ReconnectingSource(
      std::move(link).value(), address, timeouts, window_s, std::move(gaps)));
}

ReconnectingSource::ReconnectingSource(std::unique_ptr<TcpLineSource> link, HostPort address,
                                       const LinkTimeouts& timeouts, double window_s,
                                       std::shared_ptr<LinkGaps> gaps)
    : link_(std::move(link)),
      address_(std::move(address)),
      timeouts_(timeouts),
      window_s_(window_s),
      gaps_(std::move(gaps)) {}

std::optional<std::string> ReconnectingSource::NextLine() {
  while (true) {
    if (std::optional<std::string> line = link_->NextLine()) return line;
    status_ = link_->status();
    if (link_->ended_normally() || InterruptRequested()) return std::nullopt;
    const Stopwatch gap;
    double pause_s = 0.1;
    bool back = false;
    while (!back && gap.Seconds() < window_s_ && !InterruptRequested()) {
      LinkTimeouts once = timeouts_;
      once.connect_s = std::min(pause_s, window_s_ - gap.Seconds());
      Result<std::unique_ptr<TcpLineSource>> link = TcpLineSource::Connect(address_, once);
      if (link.ok()) {
        link_ = std::move(link).value();
        back = true;
      } else {
        std::this_thread::sleep_for(std::chrono::duration<double>(pause_s));
        pause_s = std::min(2 * pause_s, 2.0);
      }
    }
    if (!back) {
      status_ =
          WithCode(MakeError(link_->name(), 0, "",
                             status_.error().message + "; not back within the " +
                                 std::to_string(static_cast<int>(window_s_)) + " s of {reconnect}"),
                   ErrorCode::kIo);
      return std::nullopt;
    }
    gaps_->reconnects += 1;
    gaps_->gap_s += gap.Seconds();
    status_ = Status();
  }
}

}  // namespace amloc
