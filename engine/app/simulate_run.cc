#include "engine/app/simulate_run.h"

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <memory>
#include <optional>
#include <sstream>
#include <thread>

#include "engine/io/atomic_file.h"
#include "engine/map/map_loader.h"
#include "engine/net/interrupt.h"
#include "engine/net/tcp_link.h"
#include "engine/sim/carmen_lines.h"
#include "engine/sim/random_pose.h"
#include "engine/sim/robot_commands.h"
#include "engine/sim/sim_log.h"

namespace amloc {
namespace {

// Checks that the robot (of `radius`) fits at every waypoint; the error names the
// first that does not and the nearest point where it would.
Status CheckWaypoints(const SimulateOptions& options, const ClearanceMap& clearance,
                      double radius) {
  for (std::size_t i = 0; i < options.waypoints.size(); ++i) {
    const Pose2& w = options.waypoints[i];
    if (clearance.Fits(w.x, w.y, radius)) continue;
    std::string message = "waypoint " + std::to_string(i + 1) + " (" + FormatParamNumber(w.x) +
                          ", " + FormatParamNumber(w.y) + ") has no room for the robot (radius " +
                          FormatParamNumber(radius) + " m)";
    if (const std::optional<Pose2> room = clearance.NearestRoom(w.x, w.y, radius)) {
      message += "; the nearest point with room is " + FormatParamNumber(room->x) + ", " +
                 FormatParamNumber(room->y);
    }
    return MakeError(options.map_path, 0, "waypoints", message);
  }
  return Status();
}

using Clock = std::chrono::steady_clock;

std::unique_ptr<Controller> MakeController(const SimulateOptions& o) {
  switch (o.controller) {
    case ControllerKind::kWaypoints:
      return MakeWaypointController(o.waypoints, o.loop_waypoints, o.goal);
    case ControllerKind::kWander:
      // Its own stream, derived from the seed, so sensor noise does not steer it.
      return MakeWanderController(o.config.seed * 0x9E3779B97F4A7C15ull + 1, o.wander);
    case ControllerKind::kWallFollow:
      return MakeWallFollowController(o.wall_follow);
    case ControllerKind::kNone:
      return nullptr;
  }
  return nullptr;
}

Result<std::vector<double>> ParseNumbers(const std::string& text, const std::string& field) {
  std::vector<double> out;
  std::string token;
  std::istringstream in(text);
  while (std::getline(in, token, ',')) {
    char* end = nullptr;
    const double v = std::strtod(token.c_str(), &end);
    while (end && *end == ' ') ++end;
    if (end == token.c_str() || *end != '\0' || !std::isfinite(v)) {
      return MakeError("", 0, field, "expected numbers separated by commas, got '" + text + "'");
    }
    out.push_back(v);
  }
  return out;
}

}  // namespace

Result<Pose2> ParsePose(const std::string& text, const std::string& field) {
  Result<std::vector<double>> v = ParseNumbers(text, field);
  if (!v.ok()) return v.error();
  if (v.value().size() != 2 && v.value().size() != 3) {
    return MakeError("", 0, field, "expected x,y[,theta], got '" + text + "'");
  }
  return Pose2{v.value()[0], v.value()[1], v.value().size() == 3 ? v.value()[2] : 0.0};
}

Result<std::vector<Pose2>> ParsePoints(const std::string& text, const std::string& field) {
  std::vector<Pose2> points;
  std::string normalised = text;
  for (char& c : normalised) {
    if (c == ';') c = ' ';
  }
  std::istringstream in(normalised);
  for (std::string pair; in >> pair;) {
    Result<std::vector<double>> v = ParseNumbers(pair, field);
    if (!v.ok()) return v.error();
    if (v.value().size() != 2)
      return MakeError("", 0, field, "expected x,y pairs, got '" + pair + "'");
    points.push_back(Pose2{v.value()[0], v.value()[1], 0});
  }
  if (points.empty()) return MakeError("", 0, field, "no points given");
  return points;
}

Result<SimulateResult> RunSimulate(const SimulateOptions& options,
                                   const SimulateCallback& callback) {
  const auto say = [&](SimulateEvent::Kind kind, const std::string& message, int port = 0) {
    if (callback) callback(SimulateEvent{kind, port, message});
  };
  Result<OccupancyMap> loaded = LoadMap(options.map_path);
  if (!loaded.ok()) return loaded.error();
  auto map = std::make_shared<OccupancyMap>(std::move(loaded).value());
  SimConfig config = options.config;
  if (options.start) {
    config.start = *options.start;
  } else {
    ClearanceMap clearance(map);
    SimRandom pick(config.seed ^ 0x5DEECE66Dull);
    Result<Pose2> start = RandomFreePose(clearance, config.robot.radius + 0.3, pick);
    if (!start.ok()) return start.error();
    config.start = start.value();
  }
  if (options.controller == ControllerKind::kWaypoints && options.waypoints.empty()) {
    return MakeError("", 0, "waypoints", "the waypoints controller needs at least one point");
  }
  Result<std::unique_ptr<RobotSimulator>> created = RobotSimulator::Create(map, config);
  if (!created.ok()) {
    Error e = created.error();
    e.file = options.map_path;
    return e;
  }
  RobotSimulator& sim = *created.value();
  if (options.controller == ControllerKind::kWaypoints) {
    Status reachable = CheckWaypoints(options, sim.clearance(), config.robot.radius);
    if (!reachable.ok()) return reachable.error();
  }
  sim.SetController(MakeController(options));

  std::unique_ptr<TcpLineServer> server;
  if (!options.serve.empty()) {
    Result<std::unique_ptr<TcpLineServer>> listening =
        ServeRobot(options.serve, "serve", options.stall_timeout_s);
    if (!listening.ok()) return listening.error();
    server = std::move(listening).value();
    say(SimulateEvent::Kind::kListening, server->name(), server->port());
    Status accepted = server->Accept(options.accept_timeout_s);
    if (!accepted.ok()) return accepted.error();
    say(SimulateEvent::Kind::kConnected, "client connected");
  }

  SimulateResult result;
  result.start = config.start;
  std::string log;
  std::vector<std::string> lines = SimLogHeaderLines(sim);
  const bool keep_log = !options.out_log.empty();
  // Sends (and records) the lines produced so far; a lost client stops the stream.
  const auto emit = [&]() {
    for (const std::string& line : lines) {
      if (keep_log) {
        log += line;
        log += '\n';
      }
      ++result.lines;
      if (server && server->connected()) {
        Status sent = server->Send(line);
        if (!sent.ok()) {
          result.client_lost = true;
          say(SimulateEvent::Kind::kWarning,
              sent.error().ToString() + " at t=" + std::to_string(sim.time()) + " s");
        }
      }
    }
    lines.clear();
  };
  emit();

  bool scripted = true;  // the command-line controller still drives
  bool goto_active = false;
  int command_lines = 0;  // lines the client has sent, numbering the replies' errors
  const Clock::time_point wall_start = Clock::now();
  while (sim.time() < options.duration_s - 1e-9) {
    if (scripted && options.stop_when_done && options.controller == ControllerKind::kWaypoints &&
        sim.controller_finished()) {
      break;
    }
    if (server && server->connected()) {
      std::vector<std::string> commands;
      Status received = server->Receive(commands);
      for (const std::string& text : commands) {
        RobotCommand::Kind kind = RobotCommand::Kind::kNone;
        const std::string reply = AnswerRobotCommand(text, ++command_lines, sim, &kind);
        if (kind == RobotCommand::Kind::kGoTo || kind == RobotCommand::Kind::kVelocity ||
            kind == RobotCommand::Kind::kStop) {
          scripted = false;
          goto_active = kind == RobotCommand::Kind::kGoTo;
        }
        if (!reply.empty()) {
          say(SimulateEvent::Kind::kCommand, text + "  ->  " + reply);
          lines.push_back(reply);
        }
      }
      if (!received.ok()) {
        result.client_lost = true;
        say(SimulateEvent::Kind::kWarning,
            received.error().ToString() + " at t=" + std::to_string(sim.time()) + " s");
      }
    }
    if (server && !server->connected() && !keep_log) break;  // nobody to simulate for
    AppendSimLogLines(sim.Step(), sim, lines);
    if (goto_active && sim.controller_finished()) {
      goto_active = false;
      lines.push_back("# EVENT GOTO reached");
    }
    emit();
    if (InterruptRequested()) {
      say(SimulateEvent::Kind::kWarning, "interrupted at t=" + std::to_string(sim.time()) + " s");
      break;
    }
    if (server && options.speedup > 0) {
      const auto due = wall_start + std::chrono::microseconds(
                                        static_cast<long long>(sim.time() / options.speedup * 1e6));
      std::this_thread::sleep_until(due);
    }
  }
  if (server && server->connected()) {
    Status ended = server->Send(std::string(kEndOfStreamLine) +
                                " simulated run over at t=" + std::to_string(sim.time()) + " s");
    if (ended.ok()) ended = server->Flush();
    if (!ended.ok()) result.client_lost = true;
    server->CloseClient();
  }
  if (keep_log) {
    Status saved = WriteTextFileAtomically(options.out_log, log);
    if (!saved.ok()) return saved.error();
  }
  result.stats = sim.stats();
  result.final_truth = sim.truth();
  result.final_odom = sim.odom();
  return result;
}

}  // namespace amloc
