// Commands a client sends a robot driver, one per line (docs/protocol.md).
#ifndef AMLOC_ENGINE_SIM_ROBOT_COMMANDS_H_
#define AMLOC_ENGINE_SIM_ROBOT_COMMANDS_H_

#include <string>

#include "engine/common/status.h"
#include "engine/sim/robot_simulator.h"

namespace amloc {

struct RobotCommand {
  enum class Kind {
    kNone,       // blank line or `#` comment: nothing to do
    kReadSonar,  // SONAR k: the next scan reads only sonar k
    kGoTo,       // GOTO ahead left: drive to the point (metres) relative to the robot
    kVelocity,   // VEL v w: hold translational (m/s) and rotational (rad/s) velocity
    kStop,       // STOP: stand still
    kPing,       // PING: answer `# PONG t`
  } kind = Kind::kNone;
  int sonar = -1;
  double a = 0;  // ahead, or v
  double b = 0;  // left, or w
};

// Returns the command on `line` (keywords case-insensitive), or an error naming the field.
Result<RobotCommand> ParseRobotCommand(const std::string& line);

// Applies `command` to `sim` and returns the reply line (a `#` comment, so the
// stream stays a valid log): `# OK …` or `# PONG t`; empty for kNone. An error
// (naming the field) for a command this robot cannot carry out.
Result<std::string> ApplyRobotCommand(const RobotCommand& command, RobotSimulator& sim);

// Returns the reply to the command on line `command_line` (1-based, counted on
// the connection) of the client: `# OK …`, `# PONG t`, or for a malformed or
// impossible command `# ERROR client:N: field: message`; empty for a blank or
// comment line. `kind`, when given, is set to the command's kind (kNone if refused).
std::string AnswerRobotCommand(const std::string& line, int command_line, RobotSimulator& sim,
                               RobotCommand::Kind* kind = nullptr);

}  // namespace amloc

#endif  // AMLOC_ENGINE_SIM_ROBOT_COMMANDS_H_
