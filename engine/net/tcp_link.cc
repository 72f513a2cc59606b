#include "engine/net/tcp_link.h"

#include <arpa/inet.h>
#include <fcntl.h>
#include <netdb.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstring>
#include <thread>

#include "engine/net/interrupt.h"

namespace amloc {
namespace {

// Returns a failure of the link named `name` (a runtime failure, not bad input).
Error LinkError(const std::string& name, const std::string& message) {
  return WithCode(MakeError(name, 0, "", message), ErrorCode::kIo);
}

// Returns the error of a wait on the link `name` cut short by SIGINT/SIGTERM.
Error Interrupted(const std::string& name, const std::string& message) {
  return WithCode(MakeError(name, 0, "", message), ErrorCode::kInterrupted);
}

using Clock = std::chrono::steady_clock;

std::string ErrnoText(int error) { return std::strerror(error); }

int MillisecondsLeft(Clock::time_point deadline) {
  const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now());
  return left.count() < 0 ? 0 : static_cast<int>(std::min<long long>(left.count(), 1 << 30));
}

Clock::time_point DeadlineIn(double seconds) {
  return Clock::now() + std::chrono::microseconds(static_cast<long long>(seconds * 1e6));
}

void SetNonBlocking(int fd) { fcntl(fd, F_SETFL, fcntl(fd, F_GETFL, 0) | O_NONBLOCK); }

std::string Seconds(double s) {
  char buffer[32];
  std::snprintf(buffer, sizeof(buffer), "%g s", s);
  return buffer;
}

// A resolved socket address, IPv4 or IPv6.
struct SocketAddress {
  sockaddr_storage storage{};
  socklen_t length = 0;
  int family = AF_INET;

  const sockaddr* get() const { return reinterpret_cast<const sockaddr*>(&storage); }
  // Returns the port (host byte order).
  int port() const {
    return ntohs(family == AF_INET6 ? reinterpret_cast<const sockaddr_in6*>(&storage)->sin6_port
                                    : reinterpret_cast<const sockaddr_in*>(&storage)->sin_port);
  }
};

// Resolves `address` (a name, an IPv4 or an IPv6 address) to a socket address:
// IPv4 where the name has one (so "localhost" stays 127.0.0.1 for both ends), else IPv6.
Result<SocketAddress> Resolve(const HostPort& address) {
  addrinfo hints{};
  hints.ai_socktype = SOCK_STREAM;
  hints.ai_flags = AI_NUMERICSERV;
  addrinfo* found = nullptr;
  const std::string port = std::to_string(address.port);
  int rc = EAI_NONAME;
  for (int family : {AF_INET, AF_INET6}) {
    hints.ai_family = family;
    rc = getaddrinfo(address.host.c_str(), port.c_str(), &hints, &found);
    if (rc == 0 && found != nullptr) break;
  }
  if (rc != 0 || found == nullptr) {
    return MakeError(address.ToString(), 0, "host",
                     std::string("cannot resolve: ") + gai_strerror(rc));
  }
  SocketAddress out;
  std::memcpy(&out.storage, found->ai_addr, found->ai_addrlen);
  out.length = found->ai_addrlen;
  out.family = found->ai_family;
  freeaddrinfo(found);
  return out;
}

// Waits for `events` on `fd` until `deadline`; returns poll's revents, 0 on
// timeout, -1 with errno (EINTR included) on failure.
int WaitFor(int fd, short events, Clock::time_point deadline) {
  pollfd p{fd, events, 0};
  const int rc = poll(&p, 1, MillisecondsLeft(deadline));
  if (rc < 0) return -1;
  return rc == 0 ? 0 : p.revents;
}

// Sends all of `data` within the stall timeout.
Status SendAll(int fd, const std::string& data, double stall_s, const std::string& name) {
  std::size_t sent = 0;
  Clock::time_point deadline = DeadlineIn(stall_s);
  while (sent < data.size()) {
    const ssize_t n = send(fd, data.data() + sent, data.size() - sent, MSG_NOSIGNAL);
    if (n > 0) {
      sent += static_cast<std::size_t>(n);
      deadline = DeadlineIn(stall_s);
      continue;
    }
    if (n < 0 && errno != EAGAIN && errno != EWOULDBLOCK && errno != EINTR) {
      return LinkError(name, "send failed: " + ErrnoText(errno));
    }
    if (InterruptRequested()) return Interrupted(name, "interrupted");
    const int ready = WaitFor(fd, POLLOUT, deadline);
    if (ready == 0) return LinkError(name, "peer not reading for " + Seconds(stall_s));
    if (ready < 0 && errno != EINTR) return LinkError(name, "poll failed: " + ErrnoText(errno));
  }
  return Status();
}

}  // namespace

Result<HostPort> ParseHostPort(const std::string& text, const std::string& field) {
  const std::size_t colon = text.rfind(':');
  if (colon == std::string::npos || colon == 0 || colon + 1 == text.size()) {
    return MakeError("", 0, field, "expected HOST:PORT, got '" + text + "'");
  }
  HostPort out;
  out.host = text.substr(0, colon);
  if (out.host.size() > 2 && out.host.front() == '[' && out.host.back() == ']') {
    out.host = out.host.substr(1, out.host.size() - 2);  // [IPv6]:PORT
  } else if (out.host.find_first_of(":[]") != std::string::npos) {
    return MakeError(
        "", 0, field,
        "expected HOST:PORT with an IPv6 host in brackets ([::1]:PORT), got '" + text + "'");
  }
  const std::string port = text.substr(colon + 1);
  char* end = nullptr;
  errno = 0;
  const long value = std::strtol(port.c_str(), &end, 10);
  if (errno != 0 || end == port.c_str() || *end != '\0' || value < 0 || value > 65535) {
    return MakeError("", 0, field, "bad port '" + port + "' (0-65535)");
  }
  out.port = static_cast<int>(value);
  return out;
}

// ---------------------------------------------------------------- TcpLineSource

TcpLineSource::TcpLineSource(int fd, std::string name, const LinkTimeouts& timeouts)
    : fd_(fd), name_(std::move(name)), timeouts_(timeouts) {}

TcpLineSource::~TcpLineSource() {
  if (fd_ >= 0) close(fd_);
}

Result<std::unique_ptr<TcpLineSource>> TcpLineSource::Connect(const HostPort& address,
                                                              const LinkTimeouts& timeouts) {
  Result<SocketAddress> resolved = Resolve(address);
  if (!resolved.ok()) return resolved.error();
  const std::string name = address.ToString();
  const Clock::time_point deadline = DeadlineIn(timeouts.connect_s);
  std::string last_error = "timed out";
  while (true) {
    const SocketAddress& sa = resolved.value();
    const int fd = socket(sa.family, SOCK_STREAM | SOCK_CLOEXEC, 0);
    if (fd < 0) return LinkError(name, "socket: " + ErrnoText(errno));
    SetNonBlocking(fd);
    int rc = connect(fd, sa.get(), sa.length);
    if (rc != 0 && errno == EINPROGRESS) {
      const int ready = WaitFor(fd, POLLOUT, deadline);
      int error = ETIMEDOUT;
      if (ready > 0) {
        socklen_t len = sizeof(error);
        getsockopt(fd, SOL_SOCKET, SO_ERROR, &error, &len);
      } else if (ready < 0) {
        error = errno;
      }
      rc = error == 0 ? 0 : -1;
      errno = error;
    }
    if (rc == 0) {
      const int one = 1;
      setsockopt(fd, IPPROTO_TCP, TCP_NODELAY, &one, sizeof(one));
      return std::unique_ptr<TcpLineSource>(new TcpLineSource(fd, name, timeouts));
    }
    last_error = ErrnoText(errno);
    close(fd);
    if (InterruptRequested()) return Interrupted(name, "interrupted while connecting");
    if (Clock::now() >= deadline) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
    if (Clock::now() >= deadline) break;
  }
  return LinkError(name,
                   "cannot connect within " + Seconds(timeouts.connect_s) + ": " + last_error);
}

std::optional<std::string> TcpLineSource::Fail(const std::string& message) {
  ended_ = true;
  status_ = LinkError(name_, message);
  return std::nullopt;
}

std::optional<std::string> TcpLineSource::NextLine() {
  if (ended_) return std::nullopt;
  while (true) {
    const std::size_t newline = buffer_.find('\n', begin_);
    if (newline != std::string::npos) {
      std::string line = buffer_.substr(begin_, newline - begin_);
      begin_ = newline + 1;
      if (begin_ > (1 << 16) && begin_ * 2 > buffer_.size()) {  // compact now and then
        buffer_.erase(0, begin_);
        begin_ = 0;
      }
      if (!line.empty() && line.back() == '\r') line.pop_back();
      if (line.rfind(kEndOfStreamLine, 0) == 0) {
        ended_ = true;
        ended_normally_ = true;
      }
      return line;
    }
    if (buffer_.size() - begin_ > timeouts_.max_line_bytes) {
      return Fail("line longer than " + std::to_string(timeouts_.max_line_bytes) + " bytes");
    }
    if (InterruptRequested()) return Fail("interrupted");
    const int ready = WaitFor(fd_, POLLIN, DeadlineIn(timeouts_.stall_s));
    if (ready == 0) return Fail("robot silent for " + Seconds(timeouts_.stall_s) + " (stalled)");
    if (ready < 0) {
      if (errno == EINTR) continue;  // the flag check above decides
      return Fail("poll failed: " + ErrnoText(errno));
    }
    char chunk[1 << 16];
    const ssize_t n = recv(fd_, chunk, sizeof(chunk), 0);
    if (n == 0) {
      return Fail("connection closed by the robot without end-of-stream (robot lost)");
    }
    if (n < 0) {
      if (errno == EINTR || errno == EAGAIN || errno == EWOULDBLOCK) continue;
      return Fail("receive failed: " + ErrnoText(errno));
    }
    buffer_.append(chunk, static_cast<std::size_t>(n));
  }
}

Status TcpLineSource::SendLine(const std::string& line) {
  if (line.find('\n') != std::string::npos) return LinkError(name_, "command contains a newline");
  return SendAll(fd_, line + "\n", timeouts_.stall_s, name_);
}

// ---------------------------------------------------------------- TcpLineServer

TcpLineServer::TcpLineServer(int listen_fd, HostPort address, const LinkTimeouts& timeouts)
    : listen_fd_(listen_fd),
      address_(std::move(address)),
      port_(address_.port),
      timeouts_(timeouts) {}

TcpLineServer::~TcpLineServer() {
  CloseClient();
  if (listen_fd_ >= 0) close(listen_fd_);
}

Result<std::unique_ptr<TcpLineServer>> TcpLineServer::Listen(const HostPort& address,
                                                             const LinkTimeouts& timeouts) {
  Result<SocketAddress> resolved = Resolve(address);
  if (!resolved.ok()) return resolved.error();
  SocketAddress sa = resolved.value();
  const int fd = socket(sa.family, SOCK_STREAM | SOCK_CLOEXEC, 0);
  if (fd < 0) return LinkError(address.ToString(), "socket: " + ErrnoText(errno));
  const int one = 1;
  setsockopt(fd, SOL_SOCKET, SO_REUSEADDR, &one, sizeof(one));
  if (bind(fd, sa.get(), sa.length) != 0 || listen(fd, 1) != 0) {
    const int error = errno;
    close(fd);
    return LinkError(address.ToString(), "cannot listen: " + ErrnoText(error));
  }
  sa.length = sizeof(sa.storage);
  getsockname(fd, reinterpret_cast<sockaddr*>(&sa.storage), &sa.length);
  SetNonBlocking(fd);
  HostPort bound = address;
  bound.port = sa.port();
  return std::unique_ptr<TcpLineServer>(new TcpLineServer(fd, bound, timeouts));
}

Status TcpLineServer::Accept(double timeout_s) {
  CloseClient();
  const Clock::time_point deadline = DeadlineIn(timeout_s);
  while (true) {
    const int fd = accept4(listen_fd_, nullptr, nullptr, SOCK_CLOEXEC | SOCK_NONBLOCK);
    if (fd >= 0) {
      const int one = 1;
      setsockopt(fd, IPPROTO_TCP, TCP_NODELAY, &one, sizeof(one));
      client_fd_ = fd;
      out_.clear();
      out_begin_ = 0;
      in_.clear();
      return Status();
    }
    if (errno != EAGAIN && errno != EWOULDBLOCK && errno != EINTR) {
      return LinkError(name(), "accept failed: " + ErrnoText(errno));
    }
    if (InterruptRequested()) return Interrupted(name(), "interrupted while waiting for a client");
    if (Clock::now() >= deadline) {
      return LinkError(name(), "no client connected within " + Seconds(timeout_s));
    }
    WaitFor(listen_fd_, POLLIN, std::min(deadline, DeadlineIn(0.2)));
  }
}

Status TcpLineServer::WriteSome() {
  while (out_begin_ < out_.size()) {
    const ssize_t n =
        send(client_fd_, out_.data() + out_begin_, out_.size() - out_begin_, MSG_NOSIGNAL);
    if (n > 0) {
      out_begin_ += static_cast<std::size_t>(n);
      continue;
    }
    if (n < 0 && (errno == EAGAIN || errno == EWOULDBLOCK || errno == EINTR)) break;
    const std::string why = n < 0 ? ErrnoText(errno) : "closed";
    CloseClient();
    return LinkError(name(), "client lost: " + why);
  }
  if (out_begin_ == out_.size()) {
    out_.clear();
    out_begin_ = 0;
  } else if (out_begin_ > (1 << 16)) {
    out_.erase(0, out_begin_);
    out_begin_ = 0;
  }
  return Status();
}

Status TcpLineServer::Send(const std::string& line) {
  if (client_fd_ < 0) return LinkError(name(), "no client connected");
  out_ += line;
  out_ += '\n';
  Status written = WriteSome();
  if (!written.ok()) return written;
  if (out_.size() - out_begin_ <= timeouts_.max_queued_bytes) return Status();
  // Over the bound: wait for the client to catch up (back-pressure), not forever.
  const Clock::time_point deadline = DeadlineIn(timeouts_.stall_s);
  while (out_.size() - out_begin_ > timeouts_.max_queued_bytes) {
    if (InterruptRequested()) return Interrupted(name(), "interrupted");
    const int ready = WaitFor(client_fd_, POLLOUT, deadline);
    if (ready == 0) {
      CloseClient();
      return LinkError(name(), "client stalled: not reading for " + Seconds(timeouts_.stall_s));
    }
    written = WriteSome();
    if (!written.ok()) return written;
  }
  return Status();
}

Status TcpLineServer::Flush() {
  if (client_fd_ < 0) return LinkError(name(), "no client connected");
  const Clock::time_point deadline = DeadlineIn(timeouts_.stall_s);
  while (out_begin_ < out_.size()) {
    Status written = WriteSome();
    if (!written.ok()) return written;
    if (out_begin_ == out_.size()) break;
    if (InterruptRequested()) return Interrupted(name(), "interrupted");
    if (WaitFor(client_fd_, POLLOUT, deadline) == 0) {
      CloseClient();
      return LinkError(name(), "client stalled: not reading for " + Seconds(timeouts_.stall_s));
    }
  }
  return Status();
}

Status TcpLineServer::Receive(std::vector<std::string>& lines) {
  if (client_fd_ < 0) return LinkError(name(), "no client connected");
  char chunk[4096];
  while (true) {
    const ssize_t n = recv(client_fd_, chunk, sizeof(chunk), 0);
    if (n > 0) {
      in_.append(chunk, static_cast<std::size_t>(n));
      if (in_.size() > timeouts_.max_line_bytes) {
        CloseClient();
        return LinkError(name(), "client sent a command line longer than " +
                                     std::to_string(timeouts_.max_line_bytes) + " bytes");
      }
      continue;
    }
    if (n < 0 && (errno == EAGAIN || errno == EWOULDBLOCK || errno == EINTR)) break;
    const std::string why =
        n == 0 ? "client closed the connection" : "receive failed: " + ErrnoText(errno);
    // Hand over the commands that arrived before the close.
    std::size_t start = 0, newline;
    while ((newline = in_.find('\n', start)) != std::string::npos) {
      lines.push_back(in_.substr(start, newline - start));
      start = newline + 1;
    }
    CloseClient();
    return LinkError(name(), why);
  }
  std::size_t start = 0, newline;
  while ((newline = in_.find('\n', start)) != std::string::npos) {
    std::string line = in_.substr(start, newline - start);
    if (!line.empty() && line.back() == '\r') line.pop_back();
    lines.push_back(std::move(line));
    start = newline + 1;
  }
  in_.erase(0, start);
  return Status();
}

void TcpLineServer::CloseClient() {
  if (client_fd_ >= 0) close(client_fd_);
  client_fd_ = -1;
}

namespace {

// Returns `open` of the address `text` (an error naming `field` when malformed)
// with a peer lost after `stall_s` seconds.
template <typename Link>
Result<std::unique_ptr<Link>> OpenLink(const std::string& text, const std::string& field,
                                       double stall_s,
                                       Result<std::unique_ptr<Link>> (*open)(const HostPort&,
                                                                             const LinkTimeouts&)) {
  Result<HostPort> address = ParseHostPort(text, field);
  if (!address.ok()) return address.error();
  LinkTimeouts timeouts;
  timeouts.stall_s = stall_s;
  return open(address.value(), timeouts);
}

}  // namespace

Result<std::unique_ptr<TcpLineSource>> ConnectToRobot(const std::string& address,
                                                      const std::string& field, double stall_s) {
  return OpenLink(address, field, stall_s, &TcpLineSource::Connect);
}

Result<std::unique_ptr<TcpLineServer>> ServeRobot(const std::string& address,
                                                  const std::string& field, double stall_s) {
  return OpenLink(address, field, stall_s, &TcpLineServer::Listen);
}

}  // namespace amloc
