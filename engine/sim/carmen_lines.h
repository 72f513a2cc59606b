// Formatting CARMEN log lines (docs/model.md §3): `NAME fields… ipc_timestamp host
// logger_timestamp`, metres and radians.
#ifndef AMLOC_ENGINE_SIM_CARMEN_LINES_H_
#define AMLOC_ENGINE_SIM_CARMEN_LINES_H_

#include <string>
#include <vector>

#include "engine/common/pose.h"

namespace amloc {

// Returns `ODOM x y theta tv rv accel ts host ts`.
std::string FormatOdomLine(const Pose2& odom, double tv, double rv, double timestamp,
                           const std::string& host);

// Returns `SONAR cone n r1..rn (x y theta)×n ts host ts`; `mounts` in the robot frame.
std::string FormatSonarLine(double cone_angle, const std::vector<double>& ranges,
                            const std::vector<Pose2>& mounts, double timestamp,
                            const std::string& host);

// Returns `FLASER n r1..rn x y theta odom_x odom_y odom_theta ts host ts` (laser
// pose and robot pose, both in the odometry frame).
std::string FormatFlaserLine(const std::vector<double>& ranges, const Pose2& laser_odom,
                             const Pose2& robot_odom, double timestamp, const std::string& host);

// Returns `TRUEPOS true_x true_y true_theta odom_x odom_y odom_theta ts host ts`.
std::string FormatTruePosLine(const Pose2& truth, const Pose2& odom, double timestamp,
                              const std::string& host);

// Returns `value` as PARAM lines write numbers (%.6g).
std::string FormatParamNumber(double value);

// Returns `PARAM name value`.
std::string FormatParamLine(const std::string& name, const std::string& value);

}  // namespace amloc

#endif  // AMLOC_ENGINE_SIM_CARMEN_LINES_H_
