#include "engine/sim/sim_log.h"

#include "engine/sim/carmen_lines.h"

namespace amloc {
std::vector<std::string> SimLogHeaderLines(const RobotSimulator& sim) {
  const SimConfig& config = sim.config();
  const OccupancyMap& map = sim.clearance().map();
  const Controller* controller = sim.controller();
  std::vector<std::string> lines{
      "# amloc simulated robot log: CARMEN format, metres and radians",
      "# map " + map.source + ", seed " + std::to_string(config.seed) + ", controller " +
          (controller ? controller->Describe() : std::string("none")),
      "# TRUEPOS follows each range line: the true pose in the map's world frame; odometry "
      "starts at 0 0 0",
      FormatParamLine("robot_radius", FormatParamNumber(config.robot.radius)),
      FormatParamLine("robot_max_speed", FormatParamNumber(config.robot.max_speed)),
      FormatParamLine("sim_seed", std::to_string(config.seed)),
      FormatParamLine("sim_start", FormatParamNumber(config.start.x) + "," + FormatParamNumber(config.start.y) + "," +
                                       FormatParamNumber(config.start.theta)),
  };
  if (config.sensor == SensorKind::kSonar) {
    lines.push_back(FormatParamLine("sonar_count", std::to_string(config.sonar.count)));
    lines.push_back(FormatParamLine("sonar_max_range", FormatParamNumber(config.sonar.max_range)));
    lines.push_back(FormatParamLine("sonar_cone", FormatParamNumber(config.sonar.cone_width)));
  } else {
    lines.push_back(FormatParamLine("laser_max_range", FormatParamNumber(config.laser.max_range)));
  }
  return lines;
}

void AppendSimLogLines(const SimStep& step, const RobotSimulator& sim,
                       std::vector<std::string>& lines) {
  const SimConfig& config = sim.config();
  const double t = step.time_s;
  if (step.odometry_due || step.scan) {
    lines.push_back(
        FormatOdomLine(step.odom, step.odom_velocity.v, step.odom_velocity.w, t, config.host));
  }
  if (!step.scan) return;
  if (config.sensor == SensorKind::kSonar) {
    std::vector<Pose2> mounts;
    for (const BeamMount& beam : sim.sonar_rig().beams) mounts.push_back(beam.mount);
    lines.push_back(
        FormatSonarLine(config.sonar.cone_width, step.scan->ranges, mounts, t, config.host));
  } else {
    lines.push_back(FormatFlaserLine(step.scan->ranges, Compose(step.odom, config.laser.mount),
                                     step.odom, t, config.host));
  }
  lines.push_back(FormatTruePosLine(step.truth, step.odom, t, config.host));
}

}  // namespace amloc
