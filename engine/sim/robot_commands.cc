#include "engine/sim/robot_commands.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <sstream>
#include <vector>

#include "engine/sim/controllers.h"

namespace amloc {
namespace {

// No ring has more sonars than this; a larger index is refused while parsing.
constexpr int kMaxSonarIndex = 1 << 20;

Result<double> ParseNumber(const std::string& text, const std::string& field) {
  char* end = nullptr;
  const double value = std::strtod(text.c_str(), &end);
  if (end == text.c_str() || *end != '\0' || !std::isfinite(value)) {
    return MakeError("", 0, field, "expected a number, got '" + text + "'");
  }
  return value;
}

std::string Format(const char* format, double a, double b) {
  char buffer[96];
  std::snprintf(buffer, sizeof(buffer), format, a, b);
  return buffer;
}

}  // namespace

Result<RobotCommand> ParseRobotCommand(const std::string& line) {
  std::istringstream in(line);
  std::vector<std::string> words;
  for (std::string w; in >> w;) words.push_back(w);
  RobotCommand command;
  if (words.empty() || words[0][0] == '#') return command;
  std::string name = words[0];
  std::transform(name.begin(), name.end(), name.begin(),
                 [](unsigned char c) { return std::toupper(c); });
  const auto expect = [&](std::size_t n, const char* usage) -> Status {
    if (words.size() != n + 1) return MakeError("", 0, name, std::string("usage: ") + usage);
    return Status();
  };
  if (name == "SONAR") {
    Status ok = expect(1, "SONAR k");
    if (!ok.ok()) return ok.error();
    Result<double> k = ParseNumber(words[1], "k");
    if (!k.ok()) return k.error();
    // Bounded before the cast: a double beyond int's range cannot become an int.
    if (k.value() < 0 || k.value() != std::floor(k.value()) || k.value() > kMaxSonarIndex) {
      return MakeError(
          "", 0, "k",
          "sonar index must be a whole number from 0 to " + std::to_string(kMaxSonarIndex));
    }
    command.kind = RobotCommand::Kind::kReadSonar;
    command.sonar = static_cast<int>(k.value());
    return command;
  }
  if (name == "GOTO" || name == "VEL") {
    Status ok = expect(2, name == "GOTO" ? "GOTO ahead left" : "VEL v w");
    if (!ok.ok()) return ok.error();
    Result<double> a = ParseNumber(words[1], name == "GOTO" ? "ahead" : "v");
    if (!a.ok()) return a.error();
    Result<double> b = ParseNumber(words[2], name == "GOTO" ? "left" : "w");
    if (!b.ok()) return b.error();
    // The protocol drives forward only (docs/protocol.md): v < 0 is refused.
    if (name == "VEL" && a.value() < 0) {
      return MakeError("", 0, "v", "must be >= 0 m/s, got " + words[1]);
    }
    command.kind = name == "GOTO" ? RobotCommand::Kind::kGoTo : RobotCommand::Kind::kVelocity;
    command.a = a.value();
    command.b = b.value();
    return command;
  }
  if (name == "STOP" || name == "PING") {
    Status ok = expect(0, name == "STOP" ? "STOP" : "PING");
    if (!ok.ok()) return ok.error();
    command.kind = name == "STOP" ? RobotCommand::Kind::kStop : RobotCommand::Kind::kPing;
    return command;
  }
  return MakeError("", 0, name, "unknown command (SONAR, GOTO, VEL, STOP, PING)");
}

Result<std::string> ApplyRobotCommand(const RobotCommand& command, RobotSimulator& sim) {
  switch (command.kind) {
    case RobotCommand::Kind::kNone:
      return std::string();
    case RobotCommand::Kind::kReadSonar:
      if (sim.config().sensor != SensorKind::kSonar) {
        return MakeError("", 0, "k", "this robot has no sonars (its sensor is a laser)");
      }
      if (command.sonar >= static_cast<int>(sim.sonar_rig().beams.size())) {
        return MakeError("", 0, "k",
                         "no sonar " + std::to_string(command.sonar) + "; the ring has 0 to " +
                             std::to_string(sim.sonar_rig().beams.size() - 1));
      }
      sim.ReadOnlySonarNext(command.sonar);
      return "# OK SONAR " + std::to_string(command.sonar);
    case RobotCommand::Kind::kGoTo:
      sim.SetController(MakeGoToController(Compose(sim.odom(), Pose2{command.a, command.b, 0})));
      return Format("# OK GOTO %.3f %.3f", command.a, command.b);
    case RobotCommand::Kind::kVelocity:
      sim.SetController(MakeVelocityController(Velocity{command.a, command.b}));
      return Format("# OK VEL %.3f %.3f", command.a, command.b);
    case RobotCommand::Kind::kStop:
      sim.SetController(MakeVelocityController(Velocity{}));
      return std::string("# OK STOP");
    case RobotCommand::Kind::kPing: {
      char buffer[48];
      std::snprintf(buffer, sizeof(buffer), "# PONG %.3f", sim.time());
      return std::string(buffer);
    }
  }
  return std::string();
}

std::string AnswerRobotCommand(const std::string& line, int command_line, RobotSimulator& sim,
                               RobotCommand::Kind* kind) {
  if (kind != nullptr) *kind = RobotCommand::Kind::kNone;
  Result<RobotCommand> command = ParseRobotCommand(line);
  Result<std::string> reply =
      command.ok() ? ApplyRobotCommand(command.value(), sim) : Result<std::string>(command.error());
  if (reply.ok()) {
    if (kind != nullptr) *kind = command.value().kind;
    return reply.value();
  }
  Error error = reply.error();
  error.file = "client";
  error.line = command_line;
  return "# ERROR " + error.ToString();
}

}  // namespace amloc
