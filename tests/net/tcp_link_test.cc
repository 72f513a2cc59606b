// The live robot link over loopback: normal streams, a dropped robot, a stalled
// robot, an over-long line, a client that stops reading, commands back.
#include "engine/net/tcp_link.h"

#include <catch2/catch.hpp>
#include <chrono>
#include <string>
#include <thread>
#include <vector>

namespace amloc {
namespace {

using Clock = std::chrono::steady_clock;

double SecondsSince(Clock::time_point t) {
  return std::chrono::duration<double>(Clock::now() - t).count();
}

LinkTimeouts Short() {
  LinkTimeouts t;
  t.connect_s = 2.0;
  t.stall_s = 0.3;
  return t;
}

std::unique_ptr<TcpLineServer> Listen(const LinkTimeouts& timeouts = Short()) {
  auto server = TcpLineServer::Listen(HostPort{"127.0.0.1", 0}, timeouts);
  REQUIRE(server.ok());
  REQUIRE(server.value()->port() > 0);
  return std::move(server).value();
}

std::unique_ptr<TcpLineSource> ConnectTo(int port, const LinkTimeouts& timeouts = Short()) {
  auto source = TcpLineSource::Connect(HostPort{"127.0.0.1", port}, timeouts);
  REQUIRE(source.ok());
  return std::move(source).value();
}

TEST_CASE("HOST:PORT parsing") {
  CHECK(ParseHostPort("127.0.0.1:5000").value().port == 5000);
  CHECK(ParseHostPort("localhost:0").value().host == "localhost");
  CHECK_FALSE(ParseHostPort("127.0.0.1").ok());
  CHECK_FALSE(ParseHostPort("127.0.0.1:99999").ok());
  CHECK_FALSE(ParseHostPort(":5").ok());
  CHECK_FALSE(ParseHostPort("host:5x").ok());
  CHECK(ParseHostPort("[::1]:5000").value().host == "::1");
  CHECK(ParseHostPort("[::1]:5000").value().ToString() == "[::1]:5000");
  CHECK_FALSE(ParseHostPort("::1:5000").ok());  // IPv6 goes in brackets
}

TEST_CASE("A stream runs over IPv6 as over IPv4") {
  auto listened = TcpLineServer::Listen(HostPort{"::1", 0}, Short());
  REQUIRE(listened.ok());
  auto server = std::move(listened).value();
  CHECK(server->name() == "[::1]:" + std::to_string(server->port()));
  std::thread robot([&] {
    REQUIRE(server->Accept(2.0).ok());
    REQUIRE(server->Send("ODOM 1 0 0 0 0 0").ok());
    REQUIRE(server->Send(std::string(kEndOfStreamLine)).ok());
    REQUIRE(server->Flush().ok());
    server->CloseClient();
  });
  auto source = TcpLineSource::Connect(HostPort{"::1", server->port()}, Short());
  REQUIRE(source.ok());
  CHECK(source.value()->NextLine().value() == "ODOM 1 0 0 0 0 0");
  CHECK(source.value()->NextLine().value() == "# END");
  CHECK_FALSE(source.value()->NextLine().has_value());
  robot.join();
  CHECK(source.value()->ended_normally());
}

TEST_CASE("A stream that ends normally is read to its end-of-stream line") {
  auto server = Listen();
  std::thread robot([&] {
    REQUIRE(server->Accept(2.0).ok());
    for (int i = 0; i < 1000; ++i)
      REQUIRE(server->Send("ODOM " + std::to_string(i) + " 0 0 0 0 0").ok());
    REQUIRE(server->Send(std::string(kEndOfStreamLine) + " done").ok());
    REQUIRE(server->Flush().ok());
    server->CloseClient();
  });
  auto source = ConnectTo(server->port());
  int lines = 0;
  std::string last;
  while (auto line = source->NextLine()) {
    last = *line;
    ++lines;
  }
  robot.join();
  CHECK(lines == 1001);
  CHECK(last == "# END done");
  CHECK(source->ended_normally());
  CHECK(source->status().ok());
}

TEST_CASE("A robot that drops the connection mid-stream is reported as lost") {
  auto server = Listen();
  std::thread robot([&] {
    REQUIRE(server->Accept(2.0).ok());
    REQUIRE(server->Send("ODOM 1 0 0 0 0 0").ok());
    REQUIRE(server->Send("ODOM 2 0 0 0").ok());
    server->CloseClient();
  });
  auto source = ConnectTo(server->port());
  CHECK(source->NextLine().value() == "ODOM 1 0 0 0 0 0");
  CHECK(source->NextLine().value() == "ODOM 2 0 0 0");
  CHECK_FALSE(source->NextLine().has_value());
  robot.join();
  CHECK_FALSE(source->ended_normally());
  REQUIRE_FALSE(source->status().ok());
  CHECK_THAT(source->status().error().message, Catch::Contains("robot lost"));
  CHECK_FALSE(source->NextLine().has_value());  // stays ended
}

TEST_CASE("A silent robot times out instead of hanging") {
  auto server = Listen();
  std::thread robot([&] { REQUIRE(server->Accept(2.0).ok()); });
  auto source = ConnectTo(server->port());
  robot.join();
  const Clock::time_point start = Clock::now();
  CHECK_FALSE(source->NextLine().has_value());
  CHECK(SecondsSince(start) < 2.0);
  REQUIRE_FALSE(source->status().ok());
  CHECK_THAT(source->status().error().message, Catch::Contains("stalled"));
  server->CloseClient();
}

TEST_CASE("An over-long line is an error, not unbounded memory") {
  LinkTimeouts timeouts = Short();
  timeouts.max_line_bytes = 1000;
  auto server = Listen();
  std::thread robot([&] {
    REQUIRE(server->Accept(2.0).ok());
    server->Send(std::string(100000, 'x'));
    server->Flush();
  });
  auto source = ConnectTo(server->port(), timeouts);
  CHECK_FALSE(source->NextLine().has_value());
  robot.join();
  REQUIRE_FALSE(source->status().ok());
  CHECK_THAT(source->status().error().message, Catch::Contains("longer than 1000"));
}

TEST_CASE(
    "A client that stops reading is dropped after the stall timeout; the queue stays bounded") {
  LinkTimeouts timeouts = Short();
  timeouts.max_queued_bytes = 64 * 1024;
  auto server = Listen(timeouts);
  std::unique_ptr<TcpLineSource> source;
  std::thread client([&] { source = ConnectTo(server->port()); });
  REQUIRE(server->Accept(2.0).ok());
  client.join();
  const Clock::time_point start = Clock::now();
  const std::string line(1000, 'r');
  Status sent;
  int count = 0;
  while (sent.ok() && count < 1000000) {
    sent = server->Send(line);
    ++count;
  }
  REQUIRE_FALSE(sent.ok());
  CHECK_THAT(sent.error().message, Catch::Contains("stalled"));
  CHECK(SecondsSince(start) < 5.0);
  CHECK_FALSE(server->connected());
}

TEST_CASE("Commands travel back to the robot, and a closing client is noticed") {
  auto server = Listen();
  std::unique_ptr<TcpLineSource> source;
  std::thread client([&] { source = ConnectTo(server->port()); });
  REQUIRE(server->Accept(2.0).ok());
  client.join();
  REQUIRE(source->SendLine("SONAR 3").ok());
  REQUIRE(source->SendLine("GOTO 1 0.5").ok());
  CHECK_FALSE(source->SendLine("two\nlines").ok());
  std::vector<std::string> commands;
  for (int i = 0; i < 50 && commands.size() < 2; ++i) {
    REQUIRE(server->Receive(commands).ok());
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  CHECK(commands == std::vector<std::string>{"SONAR 3", "GOTO 1 0.5"});
  source.reset();  // the localizer goes away
  Status received;
  for (int i = 0; i < 50 && received.ok(); ++i) {
    received = server->Receive(commands);
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  REQUIRE_FALSE(received.ok());
  CHECK_THAT(received.error().message, Catch::Contains("closed"));
}

TEST_CASE("Connecting to a port nobody listens on fails within the timeout") {
  int port;
  {
    auto server = Listen();
    port = server->port();
  }  // closed again
  LinkTimeouts timeouts = Short();
  timeouts.connect_s = 0.3;
  const Clock::time_point start = Clock::now();
  auto source = TcpLineSource::Connect(HostPort{"127.0.0.1", port}, timeouts);
  CHECK_FALSE(source.ok());
  CHECK(SecondsSince(start) < 2.0);
  auto no_server = TcpLineServer::Listen(HostPort{"127.0.0.1", port}, timeouts);
  REQUIRE(no_server.ok());
  CHECK_FALSE(no_server.value()->Accept(0.2).ok());
}

}  // namespace
}  // namespace amloc
