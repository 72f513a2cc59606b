// A robot link that comes back: a drop mid-stream is bridged by connecting
// again, the gap counted; a robot that stays away ends the stream with the drop's
// cause and the window; a normal end is not a drop.
#include "engine/net/reconnecting_source.h"

#include <catch2/catch.hpp>
#include <chrono>
#include <string>
#include <thread>
#include <vector>

namespace amloc {
namespace {

// A stall timeout well above the robot's pause, so the pause is not a second drop.
LinkTimeouts Short() {
  LinkTimeouts t;
  t.connect_s = 2.0;
  t.stall_s = 2.0;
  return t;
}

std::unique_ptr<TcpLineServer> Listen() {
  auto server = TcpLineServer::Listen(HostPort{"127.0.0.1", 0}, Short());
  REQUIRE(server.ok());
  return std::move(server).value();
}

std::unique_ptr<ReconnectingSource> ConnectTo(int port, double window_s,
                                              std::shared_ptr<LinkGaps> gaps) {
  auto source =
      ReconnectingSource::Connect(HostPort{"127.0.0.1", port}, Short(), window_s, std::move(gaps));
  REQUIRE(source.ok());
  return std::move(source).value();
}

// Returns every line `source` yields.
std::vector<std::string> ReadAll(ReconnectingSource& source) {
  std::vector<std::string> lines;
  while (auto line = source.NextLine()) lines.push_back(*line);
  return lines;
}

TEST_CASE("A robot that drops and comes back is read on, the gap counted") {
  auto server = Listen();
  std::thread robot([&] {
    REQUIRE(server->Accept(2.0).ok());
    REQUIRE(server->Send("ODOM 1 0 0 0 0 0").ok());
    REQUIRE(server->Flush().ok());
    server->CloseClient();  // the robot's driver restarts …
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
    REQUIRE(server->Accept(5.0).ok());  // … and the localizer is back
    REQUIRE(server->Send("ODOM 2 0 0 0 0 0").ok());
    REQUIRE(server->Send(std::string(kEndOfStreamLine)).ok());
    REQUIRE(server->Flush().ok());
    server->CloseClient();
  });
  auto gaps = std::make_shared<LinkGaps>();
  auto source = ConnectTo(server->port(), 5.0, gaps);
  const std::vector<std::string> lines = ReadAll(*source);
  robot.join();
  CHECK(lines == std::vector<std::string>{"ODOM 1 0 0 0 0 0", "ODOM 2 0 0 0 0 0", "# END"});
  CHECK(source->status().ok());
  CHECK(gaps->reconnects == 1);
  CHECK(gaps->gap_s > 0.0);
  CHECK(gaps->gap_s < 5.0);
}

TEST_CASE("A robot that stays away ends the stream after the window, saying why") {
  auto gaps = std::make_shared<LinkGaps>();
  std::unique_ptr<ReconnectingSource> source;
  {
    auto server = Listen();
    std::thread robot([&] {
      REQUIRE(server->Accept(2.0).ok());
      REQUIRE(server->Send("ODOM 1 0 0 0 0 0").ok());
      REQUIRE(server->Flush().ok());
    });
    source = ConnectTo(server->port(), 0.8, gaps);
    robot.join();
    CHECK(source->NextLine().value() == "ODOM 1 0 0 0 0 0");
  }  // the robot is gone for good
  const auto start = std::chrono::steady_clock::now();
  CHECK_FALSE(source->NextLine().has_value());
  const double waited =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  CHECK(waited < 4.0);
  REQUIRE_FALSE(source->status().ok());
  CHECK_THAT(source->status().error().message, Catch::Contains("not back within"));
  CHECK(gaps->reconnects == 0);
}

}  // namespace
}  // namespace amloc
