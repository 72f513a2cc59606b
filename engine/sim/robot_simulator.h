// A simulated differential-drive robot in an occupancy map (`amloc simulate`):
// true motion with a reactive velocity filter, noisy odometry, and a sonar ring
// or a laser. Each step hands its readings as data (SimStep); engine/sim/sim_log.h
// writes them as the CARMEN lines a real robot's logger would.
#ifndef AMLOC_ENGINE_SIM_ROBOT_SIMULATOR_H_
#define AMLOC_ENGINE_SIM_ROBOT_SIMULATOR_H_

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "engine/common/pose.h"
#include "engine/common/status.h"
#include "engine/map/occupancy_map.h"
#include "engine/sensor/sensor_rig.h"
#include "engine/control/clearance_map.h"
#include "engine/control/controller.h"
#include "engine/sim/range_sim.h"
#include "engine/sim/sim_random.h"

namespace amloc {

// Odometry error of the wheel encoders. Random errors are independent per
// simulation step with variances proportional to the motion, so after driving d
// metres the distance error has σ = trans_sigma_per_sqrt_m · √d (and likewise for
// the others); the biases are systematic (a wrong wheel radius or wheel base).
struct OdometryError {
  double trans_sigma_per_sqrt_m = 0.02;                 // metres after 1 m driven
  double rot_sigma_per_sqrt_rad = 0.02;                 // rad after 1 rad turned
  double rot_sigma_per_sqrt_m = DegreesToRadians(1.0);  // rad of heading drift after 1 m
  double trans_scale_bias = 0.0;                        // fraction of the distance
  double rot_bias_per_m = 0.0;                          // rad per metre driven

  // Returns perfect odometry.
  static OdometryError None() { return OdometryError{0, 0, 0, 0, 0}; }
};

// The simulated laser: `beams` rays over 180° starting at −90° (FLASER), mounted
// at `mount` in the robot frame.
struct SimLaserSpec {
  int beams = 180;
  double max_range = 8.0;
  Pose2 mount{0, 0, 0};
};

struct SimConfig {
  RobotSpec robot;
  OdometryError odometry;
  SensorKind sensor = SensorKind::kSonar;
  SonarRingSpec sonar;  // the ring's geometry (B21 by default)
  RangeNoise sonar_noise = RangeNoise::Sonar();
  SimLaserSpec laser;
  RangeNoise laser_noise = RangeNoise::Laser();
  double step_s = 0.05;        // simulation and control step
  double odom_period_s = 0.1;  // an ODOM line this often
  double scan_period_s = 0.5;  // a range scan (with ODOM and TRUEPOS) this often
  std::uint64_t seed = 1;
  Pose2 start;  // true start pose in the world; odometry starts at 0, 0, 0
  std::string host = "amloc-sim";
};

// Counts over a run.
struct SimStats {
  double time_s = 0;
  double distance_m = 0;
  double turned_rad = 0;
  int scans = 0;
  // Steps where the filter's choice still met an obstacle: the bumper stopped the
  // robot, and the next control step is told where (ControlContext::bump_bearing).
  int emergency_stops = 0;
  double min_clearance_m = 0;
};

// A range scan as the robot reports it: a sonar ring's readings to 0.1 mm
// (negative: not read) or a laser's to 1 mm, in beam order.
struct SimScan {
  std::vector<double> ranges;
};

// What one step produced: the odometry (with the velocity the encoders measure)
// and the truth after it, and the scan when one was taken.
struct SimStep {
  double time_s = 0;
  Pose2 truth;  // world
  Pose2 odom;   // odometry frame
  Velocity odom_velocity;
  bool odometry_due = false;  // an odometry report is due (every odom_period_s)
  std::optional<SimScan> scan;  // every scan_period_s, with an odometry report
};

class RobotSimulator {
 public:
  // Returns a simulator of `map`; an error when the start pose leaves no room for
  // the robot or a period is not a positive multiple of the step.
  static Result<std::unique_ptr<RobotSimulator>> Create(std::shared_ptr<const OccupancyMap> map,
                                                        const SimConfig& config);

  // Advances one step and returns what it produced.
  SimStep Step();
  // Advances one step and appends its log lines (AppendSimLogLines) to `lines`.
  void Step(std::vector<std::string>& lines);

  // Replaces the controller (nullptr: stand still).
  void SetController(std::unique_ptr<Controller> controller);
  // Turns the safe-velocity filter (SafeVelocity on the true surroundings) on or
  // off (on by default). Off, the controller alone avoids obstacles, within the
  // speed limits; a step that would still overlap an obstacle is stopped (and
  // counted as an emergency stop) either way.
  void SetVelocityFilter(bool enabled) { velocity_filter_ = enabled; }
  // Makes the next scan read only sonar `k` (the others report -1, "not read").
  void ReadOnlySonarNext(int k) { only_sonar_next_ = k; }
  // Returns the sonar ring's mounts (robot frame), in order.
  const SensorRig& sonar_rig() const { return sonar_rig_; }

  const Pose2& truth() const { return truth_; }
  const Pose2& odom() const { return odom_; }
  double time() const { return steps_ * config_.step_s; }
  const SimStats& stats() const { return stats_; }
  const SimConfig& config() const { return config_; }
  const ClearanceMap& clearance() const { return clearance_; }
  // Returns whether the controller has finished (or there is none).
  bool controller_finished() const { return !controller_ || controller_->Finished(); }
  const Controller* controller() const { return controller_.get(); }

 private:
  RobotSimulator(std::shared_ptr<const OccupancyMap> map, const SimConfig& config);
  // Returns the scan of the sensor at the current pose.
  SimScan Scan();

  SimConfig config_;
  ClearanceMap clearance_;
  SensorRig sonar_rig_;
  SimRandom rng_;
  std::unique_ptr<Controller> controller_;
  Pose2 truth_;
  Pose2 odom_;
  Velocity velocity_;       // true current velocity
  Velocity odom_velocity_;  // as the encoders measure it
  std::int64_t steps_ = 0;
  std::int64_t odom_every_ = 2;
  std::int64_t scan_every_ = 10;
  int only_sonar_next_ = -1;
  bool velocity_filter_ = true;
  std::optional<double> bump_bearing_;  // for the next control step
  SimStats stats_;
};

}  // namespace amloc

#endif  // AMLOC_ENGINE_SIM_ROBOT_SIMULATOR_H_
