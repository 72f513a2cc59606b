// `amloc simulate`: run a simulated robot in a map and write its CARMEN log, or
// serve it as a live robot over TCP (docs/protocol.md).
#ifndef AMLOC_ENGINE_APP_SIMULATE_RUN_H_
#define AMLOC_ENGINE_APP_SIMULATE_RUN_H_

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "engine/common/status.h"
#include "engine/sim/controllers.h"
#include "engine/sim/robot_simulator.h"

namespace amloc {

enum class ControllerKind { kWaypoints, kWander, kWallFollow, kNone };

struct SimulateOptions {
  std::string map_path;
  SimConfig config;
  std::optional<Pose2> start;  // unset: a random free pose drawn from the seed
  ControllerKind controller = ControllerKind::kWander;
  std::vector<Pose2> waypoints;  // world x, y
  bool loop_waypoints = false;
  GoalParams goal;
  WanderParams wander;
  WallFollowParams wall_follow;
  double duration_s = 60;
  bool stop_when_done = true;  // end the run when the waypoints are done
  // Outputs: a log file and/or a live server.
  std::string out_log;
  std::string serve;     // HOST:PORT ("" = no server)
  double speedup = 1.0;  // simulated seconds per wall second when serving; 0 = no pacing
  double accept_timeout_s = 60;
  double stall_timeout_s = 10;
};

// What the caller hears (printing is the caller's).
struct SimulateEvent {
  enum class Kind { kListening, kConnected, kCommand, kWarning } kind = Kind::kWarning;
  int port = 0;
  std::string message;
};
using SimulateCallback = std::function<void(const SimulateEvent&)>;

struct SimulateResult {
  SimStats stats;
  Pose2 start;
  Pose2 final_truth;
  Pose2 final_odom;
  int lines = 0;
  bool client_lost = false;  // the live client went away before the end
};

// Parses "x,y,theta" (theta in radians, optional) into a pose, or an error naming `field`.
Result<Pose2> ParsePose(const std::string& text, const std::string& field);
// Parses "x,y;x,y;…" (or space separated pairs) into points, or an error naming `field`.
Result<std::vector<Pose2>> ParsePoints(const std::string& text, const std::string& field);

// Runs the simulation: writes options.out_log (atomically, at the end) and/or
// streams to one TCP client. Errors: bad map or start, unwritable log, a server
// that cannot listen or gets no client in time; a client lost mid-run is
// reported through the result (the log, if asked for, is still written).
Result<SimulateResult> RunSimulate(const SimulateOptions& options,
                                   const SimulateCallback& callback);

}  // namespace amloc

#endif  // AMLOC_ENGINE_APP_SIMULATE_RUN_H_
