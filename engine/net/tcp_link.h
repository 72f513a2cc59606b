// Line-oriented TCP links between a robot driver and the localizer (protocol in
// docs/protocol.md): the driver streams CARMEN log lines, the localizer may send
// commands back, one per line. Every wait is bounded by poll() timeouts, queues
// are bounded, and a broken link ends with an error value, never a hang.
#ifndef AMLOC_ENGINE_NET_TCP_LINK_H_
#define AMLOC_ENGINE_NET_TCP_LINK_H_

#include <cstddef>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "engine/common/status.h"
#include "engine/log/log_reader.h"

namespace amloc {

// The comment line a driver sends before closing a stream that ended normally.
inline constexpr const char* kEndOfStreamLine = "# END";

struct HostPort {
  std::string host = "127.0.0.1";
  int port = 0;
  // Returns "host:port", an IPv6 host in brackets ("[::1]:5000").
  std::string ToString() const {
    const bool ipv6 = host.find(':') != std::string::npos;
    return (ipv6 ? "[" + host + "]" : host) + ":" + std::to_string(port);
  }
};

// Returns HOST:PORT parsed (port 0–65535; 0 lets a server pick one; an IPv6
// host in brackets, [::1]:PORT), or an error naming `field`.
Result<HostPort> ParseHostPort(const std::string& text, const std::string& field = "address");

struct LinkTimeouts {
  double connect_s = 10.0;                 // keep retrying a refused connection this long
  double stall_s = 10.0;                   // a peer silent (or not reading) this long is lost
  std::size_t max_line_bytes = 1 << 20;    // longer lines are an error
  std::size_t max_queued_bytes = 1 << 20;  // a server's send queue bound
};

// The localizer's end: reads lines from a robot driver.
class TcpLineSource : public LineSource {
 public:
  // Connects to `address`, retrying while the connection is refused for up to
  // timeouts.connect_s; an error when it cannot.
  static Result<std::unique_ptr<TcpLineSource>> Connect(const HostPort& address,
                                                        const LinkTimeouts& timeouts);
  ~TcpLineSource() override;
  TcpLineSource(const TcpLineSource&) = delete;
  TcpLineSource& operator=(const TcpLineSource&) = delete;

  // Returns the next line, or nullopt when the stream ends: after the driver's
  // end-of-stream line (status() ok), or on a closed connection, a stall, an
  // over-long line, a socket error or an interrupt (status() says which).
  std::optional<std::string> NextLine() override;
  const std::string& name() const override { return name_; }
  // Sends one command line to the driver (a newline is appended); bounded by the stall timeout.
  Status SendLine(const std::string& line);
  // Returns whether the driver sent its end-of-stream line.
  bool ended_normally() const { return ended_normally_; }

 private:
  TcpLineSource(int fd, std::string name, const LinkTimeouts& timeouts);
  std::optional<std::string> Fail(const std::string& message);

  int fd_;
  std::string name_;
  LinkTimeouts timeouts_;
  std::string buffer_;
  std::size_t begin_ = 0;
  bool ended_ = false;
  bool ended_normally_ = false;
};

// The driver's end: listens on an address, serves one client at a time.
class TcpLineServer {
 public:
  // Binds and listens on `address` (port 0: any free port, see port()).
  static Result<std::unique_ptr<TcpLineServer>> Listen(const HostPort& address,
                                                       const LinkTimeouts& timeouts);
  ~TcpLineServer();
  TcpLineServer(const TcpLineServer&) = delete;
  TcpLineServer& operator=(const TcpLineServer&) = delete;

  // Returns the port actually bound.
  int port() const { return port_; }
  // Waits up to `timeout_s` for a client; an error on timeout or interrupt.
  Status Accept(double timeout_s);
  // Queues `line` (a newline is appended) and sends what the socket takes. While
  // the queue exceeds its bound it waits for the client to read, up to the stall
  // timeout; then the client is lost (an error).
  Status Send(const std::string& line);
  // Sends everything queued, waiting up to the stall timeout.
  Status Flush();
  // Appends to `lines` the complete command lines received so far, without
  // waiting; an error when the client closed the connection or the link broke.
  Status Receive(std::vector<std::string>& lines);
  // Closes the client connection (the listening socket stays open).
  void CloseClient();
  // Returns whether a client is connected.
  bool connected() const { return client_fd_ >= 0; }
  std::string name() const { return address_.ToString(); }

 private:
  TcpLineServer(int listen_fd, HostPort address, const LinkTimeouts& timeouts);
  // Writes queued bytes without blocking; an error when the socket broke.
  Status WriteSome();

  int listen_fd_;
  int client_fd_ = -1;
  HostPort address_;
  int port_;
  LinkTimeouts timeouts_;
  std::string out_;
  std::size_t out_begin_ = 0;
  std::string in_;
};

// Returns a connection to the robot at `address` ("HOST:PORT"; a bad one is an
// error naming `field`), where a robot silent for `stall_s` seconds is lost.
Result<std::unique_ptr<TcpLineSource>> ConnectToRobot(const std::string& address,
                                                      const std::string& field, double stall_s);

// Returns a server listening on `address` ("HOST:PORT"; a bad one is an error
// naming `field`), where a client not reading for `stall_s` seconds is dropped.
Result<std::unique_ptr<TcpLineServer>> ServeRobot(const std::string& address,
                                                  const std::string& field, double stall_s);

}  // namespace amloc

#endif  // AMLOC_ENGINE_NET_TCP_LINK_H_
