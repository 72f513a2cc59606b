// `amloc simulate`: a simulated robot in a map, writing a CARMEN log or serving
// as a live robot over TCP.
#include <cstdio>
#include <fstream>
#include <memory>
#include <string>

#include "cli/commands.h"
#include "cli/common_options.h"
#include "cli/exit_codes.h"
#include "cli/validators.h"
#include "engine/app/simulate_run.h"

namespace amloc::cli {
namespace {

struct SimulateArgs {
  SimulateOptions options;
  std::string start;
  std::string controller = "wander";
  std::string waypoints;
  std::string sensor = "sonar";
  std::string wall_side = "right";
  std::string port_file;
  bool no_noise = false;
  bool quiet = false;
  double rot_bias_deg_per_m = 0;
  double rot_sigma_deg_per_sqrt_m = RadiansToDegrees(OdometryError{}.rot_sigma_per_sqrt_m);
  // Angles typed in degrees, turned into the engine's radians before the run.
  double sonar_spacing_deg = RadiansToDegrees(SonarRingSpec{}.spacing);
  double sonar_cone_deg = RadiansToDegrees(SonarRingSpec{}.cone_width);
  double rot_sigma_deg_per_sqrt_rad = RadiansToDegrees(OdometryError{}.rot_sigma_per_sqrt_rad);
};

int RunSimulateCommand(SimulateArgs& args) {
  SimulateOptions& o = args.options;
  if (o.out_log.empty() && o.serve.empty()) {
    return ReportError(MakeError("", 0, "--out", "give --out LOG and/or --serve HOST:PORT"));
  }
  if (!args.start.empty()) {
    Result<Pose2> start = ParsePose(args.start, "--start");
    if (!start.ok()) return ReportError(start.error());
    Pose2 pose = start.value();
    pose.theta = WrapAngle(DegreesToRadians(pose.theta));  // typed in degrees
    o.start = pose;
  }
  o.controller = args.controller == "waypoints"     ? ControllerKind::kWaypoints
                 : args.controller == "wall-follow" ? ControllerKind::kWallFollow
                 : args.controller == "none"        ? ControllerKind::kNone
                                                    : ControllerKind::kWander;
  if (!args.waypoints.empty()) {
    Result<std::vector<Pose2>> points = ParsePoints(args.waypoints, "--waypoints");
    if (!points.ok()) return ReportError(points.error());
    o.waypoints = points.value();
  }
  o.config.sensor = args.sensor == "laser" ? SensorKind::kLaser : SensorKind::kSonar;
  o.wall_follow.right_hand = args.wall_side == "right";
  o.config.odometry.rot_bias_per_m = DegreesToRadians(args.rot_bias_deg_per_m);
  o.config.odometry.rot_sigma_per_sqrt_m = DegreesToRadians(args.rot_sigma_deg_per_sqrt_m);
  o.config.odometry.rot_sigma_per_sqrt_rad = DegreesToRadians(args.rot_sigma_deg_per_sqrt_rad);
  o.config.sonar.spacing = DegreesToRadians(args.sonar_spacing_deg);
  o.config.sonar.cone_width = DegreesToRadians(args.sonar_cone_deg);
  if (args.no_noise) {
    o.config.sonar_noise = RangeNoise::None();
    o.config.laser_noise = RangeNoise::None();
    o.config.odometry = OdometryError::None();
  }
  const bool quiet = args.quiet;
  const std::string port_file = args.port_file;
  Result<SimulateResult> result = RunSimulate(o, [quiet, port_file](const SimulateEvent& e) {
    switch (e.kind) {
      case SimulateEvent::Kind::kListening:
        if (!port_file.empty()) {
          // Written then renamed, so a reader never sees a half-written number.
          const std::string partial = port_file + ".partial";
          std::ofstream(partial) << e.port << "\n";
          std::rename(partial.c_str(), port_file.c_str());
        }
        std::fprintf(stderr, "amloc: robot listening on %s\n", e.message.c_str());
        break;
      case SimulateEvent::Kind::kConnected:
        if (!quiet) std::fprintf(stderr, "amloc: %s\n", e.message.c_str());
        break;
      case SimulateEvent::Kind::kCommand:
        if (!quiet) std::fprintf(stderr, "amloc: command %s\n", e.message.c_str());
        break;
      case SimulateEvent::Kind::kWarning:
        std::fprintf(stderr, "amloc: warning: %s\n", e.message.c_str());
        break;
    }
  });
  if (!result.ok()) return ReportError(result.error());
  const SimulateResult& r = result.value();
  std::printf(
      "simulated %.1f s from (%.2f, %.2f, %.0f deg): %.1f m driven, %d scans, %d lines, "
      "min clearance %.3f m, %d emergency stops\n",
      r.stats.time_s, r.start.x, r.start.y, RadiansToDegrees(r.start.theta), r.stats.distance_m,
      r.stats.scans, r.lines, r.stats.min_clearance_m, r.stats.emergency_stops);
  if (!o.out_log.empty()) std::printf("log written to %s\n", o.out_log.c_str());
  if (r.client_lost) {
    std::fprintf(stderr, "amloc: error: the live client was lost before the end of the run\n");
    return kExitIncomplete;
  }
  return 0;
}

}  // namespace

CommandRunner AddSimulateCommand(CLI::App& app) {
  auto args = std::make_shared<SimulateArgs>();
  SimulateOptions& o = args->options;
  SimConfig& c = o.config;
  CLI::App* command =
      app.add_subcommand("simulate",
                         "A simulated differential-drive robot in a map: writes a CARMEN log with "
                         "TRUEPOS, or serves as a live robot over TCP");
  command->add_option("--map", o.map_path, "Map: ROS map_server YAML, or a CMU .dat[.gz] map")
      ->required()
      ->check(CLI::ExistingFile);
  command->add_option("--out", o.out_log,
                      "Write the CARMEN log (ODOM, SONAR/FLASER, TRUEPOS) here");
  command->add_option(
      "--serve", o.serve,
      "Serve as a live robot on HOST:PORT (port 0 = any free port; see --port-file)");
  command
      ->add_option("--speedup", o.speedup,
                   "When serving: simulated seconds per wall-clock second (0 = as fast as the "
                   "client reads)")
      ->check(NonNegative());
  command->add_option("--port-file", args->port_file, "When serving: write the bound port here");
  command
      ->add_option("--accept-timeout", o.accept_timeout_s,
                   "When serving: seconds to wait for a client")
      ->check(Positive());
  command
      ->add_option("--stall-timeout", o.stall_timeout_s,
                   "When serving: a client not reading for this many seconds is dropped")
      ->check(Positive());
  command->add_option("--start", args->start,
                      "True start pose x,y,theta (metres, world frame; theta in degrees); "
                      "default: random free pose from the seed");
  command->add_option("--seed", c.seed, "Random seed (motion noise, sensor noise, wandering)");
  command->add_option("--duration", o.duration_s, "Simulated seconds")->check(Positive());
  command->add_option("--controller", args->controller, "waypoints, wander, wall-follow or none")
      ->check(CLI::IsMember({"waypoints", "wander", "wall-follow", "none"}));
  command->add_option("--waypoints", args->waypoints,
                      "Points to visit, world metres: \"x,y x,y ...\" (or ';'-separated)");
  command->add_flag("--loop", o.loop_waypoints, "Start the waypoints over after the last");
  command->add_flag(
      "--no-stop", [&o](std::int64_t) { o.stop_when_done = false; },
      "Keep running (standing still) after the last waypoint until --duration");
  command->add_option("--wall-side", args->wall_side, "wall-follow: keep the wall on this side")
      ->check(CLI::IsMember({"right", "left"}));
  command
      ->add_option("--wall-distance", o.wall_follow.distance, "wall-follow: metres from the wall")
      ->check(Positive());
  command->add_option("--sensor", args->sensor, "Range sensor: sonar (B21 ring) or laser (FLASER)")
      ->check(CLI::IsMember({"sonar", "laser"}));
  command->add_option("--sonars", c.sonar.count, "Sonars in the ring")->check(InRange(1, 360));
  command->add_option("--sonar-spacing", args->sonar_spacing_deg, "Angle between sonars (deg)");
  command->add_option("--sonar-cone", args->sonar_cone_deg, "Sonar cone, full opening angle (deg)")
      ->check(NonNegative());
  command->add_option("--sonar-max-range", c.sonar.max_range, "Sonar maximum range (m)")
      ->check(Positive());
  command->add_option("--laser-beams", c.laser.beams, "Laser beams over 180 degrees")
      ->check(InRange(2, 3600));
  command->add_option("--laser-max-range", c.laser.max_range, "Laser maximum range (m)")
      ->check(Positive());
  RangeNoise& sn = c.sonar_noise;
  command
      ->add_option("--sonar-sigma", sn.range_sigma, "Sonar noise: std. dev. of a correct echo (m)")
      ->check(NonNegative());
  command
      ->add_option("--sonar-sigma-per-m", sn.range_sigma_per_m,
                   "Sonar noise: extra std. dev. per metre")
      ->check(NonNegative());
  command
      ->add_option("--sonar-specular", sn.miss_prob,
                   "Sonar noise: probability of a specular miss (reads max range)")
      ->check(InRange(0.0, 1.0));
  command->add_option("--sonar-short", sn.short_prob, "Sonar noise: probability of a short reading")
      ->check(InRange(0.0, 1.0));
  command
      ->add_option("--sonar-random", sn.random_prob, "Sonar noise: probability of a random reading")
      ->check(InRange(0.0, 1.0));
  RangeNoise& ln = c.laser_noise;
  command->add_option("--laser-sigma", ln.range_sigma, "Laser noise: std. dev. of a reading (m)")
      ->check(NonNegative());
  OdometryError& oe = c.odometry;
  command
      ->add_option("--odom-trans-sigma", oe.trans_sigma_per_sqrt_m,
                   "Odometry error: std. dev. of the distance after 1 m (grows with sqrt)")
      ->check(NonNegative());
  command
      ->add_option("--odom-rot-sigma", args->rot_sigma_deg_per_sqrt_rad,
                   "Odometry error: std. dev. (deg) of the heading after turning 1 rad (57.3 deg; "
                   "grows with sqrt)")
      ->check(NonNegative());
  command
      ->add_option("--odom-drift-sigma", args->rot_sigma_deg_per_sqrt_m,
                   "Odometry error: std. dev. (deg) of the heading after driving 1 m")
      ->check(NonNegative());
  command->add_option("--odom-scale-bias", oe.trans_scale_bias,
                      "Odometry error: systematic fraction of the distance");
  command->add_option("--odom-rot-bias", args->rot_bias_deg_per_m,
                      "Odometry error: systematic heading drift (deg per metre)");
  command->add_flag("--no-noise", args->no_noise, "Perfect sensors and odometry");
  command->add_option("--radius", c.robot.radius, "Robot radius (m)")->check(Positive());
  command->add_option("--max-speed", c.robot.max_speed, "Maximum speed (m/s)")->check(Positive());
  command->add_option("--scan-period", c.scan_period_s, "Seconds between range scans")
      ->check(Positive());
  command->add_option("--odom-period", c.odom_period_s, "Seconds between ODOM lines")
      ->check(Positive());
  command->add_flag("--quiet", args->quiet, "No progress lines");
  return RunWhenChosen(command, args, RunSimulateCommand);
}

}  // namespace amloc::cli
