#include "engine/control/robot_spec.h"

#include <cmath>

namespace amloc {

Pose2 DriveArc(const Pose2& p, double v, double w, double t) {
  if (std::fabs(w) < 1e-9) {
    return {p.x + v * t * std::cos(p.theta), p.y + v * t * std::sin(p.theta), p.theta};
  }
  const double theta = p.theta + w * t;
  const double r = v / w;
  return {p.x + r * (std::sin(theta) - std::sin(p.theta)),
          p.y - r * (std::cos(theta) - std::cos(p.theta)), WrapAngle(theta)};
}

}  // namespace amloc
