// The simulator's readings as CARMEN log lines (docs/model.md §3), what a real
// robot's logger would write: the header, then per step ODOM every
// odom_period_s, and with each scan ODOM, SONAR or FLASER, and TRUEPOS.
#ifndef AMLOC_ENGINE_SIM_SIM_LOG_H_
#define AMLOC_ENGINE_SIM_SIM_LOG_H_

#include <string>
#include <vector>

#include "engine/sim/robot_simulator.h"

namespace amloc {

// Returns the comment and PARAM lines that open the log of `sim`.
std::vector<std::string> SimLogHeaderLines(const RobotSimulator& sim);

// Appends the lines of `step` (one step of `sim`) to `lines`.
void AppendSimLogLines(const SimStep& step, const RobotSimulator& sim,
                       std::vector<std::string>& lines);

}  // namespace amloc

#endif  // AMLOC_ENGINE_SIM_SIM_LOG_H_
