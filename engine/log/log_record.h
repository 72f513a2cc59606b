// Messages read from robot logs (CARMEN text logs and the CMU Wean Hall format),
// in metres and radians whatever the file's units.
#ifndef AMLOC_ENGINE_LOG_LOG_RECORD_H_
#define AMLOC_ENGINE_LOG_LOG_RECORD_H_

#include <string>
#include <variant>
#include <vector>

#include "engine/common/pose.h"

namespace amloc {

// ODOM x y theta tv rv accel (or Wean `O`): the odometry pose.
struct OdometryRecord {
  Pose2 odom;
  double translational_velocity = 0;
  double rotational_velocity = 0;
  double timestamp = 0;
};

// A planar laser scan: FLASER, ROBOTLASER1 or a Wean `L` line. Beam i points at
// start_angle + i·angular_resolution in the laser's frame. Ranges are kept as
// read (NaN, negative and huge values included); the sensor model decides what
// counts as a reading.
struct LaserRecord {
  double start_angle = 0;
  double angular_resolution = 0;
  double max_range = 0;  // 0 when the message does not say
  std::vector<double> ranges;
  Pose2 laser_odom;  // laser pose in the odometry frame
  Pose2 robot_odom;  // robot pose in the odometry frame
  double timestamp = 0;
};

// SONAR cone_angle n r1..rn (x y theta)×n: ranges with each sonar's pose in the robot frame.
struct SonarRecord {
  double cone_angle = 0;
  std::vector<double> ranges;
  std::vector<Pose2> sensor_poses;
  double timestamp = 0;
};

// TRUEPOS true_x true_y true_theta odom_x odom_y odom_theta: the reference pose.
struct TruePoseRecord {
  Pose2 truth;
  Pose2 odom;
  double timestamp = 0;
};

// PARAM name value.
struct ParamRecord {
  std::string name;
  std::string value;
};

using LogRecord =
    std::variant<OdometryRecord, LaserRecord, SonarRecord, TruePoseRecord, ParamRecord>;

}  // namespace amloc

#endif  // AMLOC_ENGINE_LOG_LOG_RECORD_H_
