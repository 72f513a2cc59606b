// A robot link that survives a drop (`--reconnect S`): when the stream breaks
// (the robot closed the connection, went silent, or the socket failed; not its
// end-of-stream line, not an interrupt) it connects again, with back-off from
// 0.1 s to 2 s between tries, for up to S seconds, and goes on with the lines of
// the new connection. The reader above it keeps its state, so the filter keeps
// the belief; the gaps are counted.
#ifndef AMLOC_ENGINE_NET_RECONNECTING_SOURCE_H_
#define AMLOC_ENGINE_NET_RECONNECTING_SOURCE_H_

#include <memory>
#include <optional>
#include <string>

#include "engine/net/tcp_link.h"

namespace amloc {

// The drops a link came back from.
struct LinkGaps {
  int reconnects = 0;
  double gap_s = 0;  // seconds between losing the robot and having it back, summed
};

class ReconnectingSource : public LineSource {
 public:
  // Connects to `address` as TcpLineSource::Connect does; drops are counted in `gaps`.
  static Result<std::unique_ptr<ReconnectingSource>> Connect(const HostPort& address,
                                                             const LinkTimeouts& timeouts,
                                                             double window_s,
                                                             std::shared_ptr<LinkGaps> gaps);

  // Returns the next line across reconnections, or nullopt at the end: the
  // robot's end-of-stream line (status() ok), an interrupt, or a drop it did not
  // come back from within the window (status() says so, with the drop's cause).
  std::optional<std::string> NextLine() override;
  const std::string& name() const override { return link_->name(); }

 private:
  ReconnectingSource(std::unique_ptr<TcpLineSource> link, HostPort address,
                     const LinkTimeouts& timeouts, double window_s, std::shared_ptr<LinkGaps> gaps);

  std::unique_ptr<TcpLineSource> link_;
  HostPort address_;
  LinkTimeouts timeouts_;
  double window_s_;
  std::shared_ptr<LinkGaps> gaps_;
};

}  // namespace amloc

#endif  // AMLOC_ENGINE_NET_RECONNECTING_SOURCE_H_
