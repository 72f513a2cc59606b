// Planar poses and angle arithmetic. Metres and radians, x right, y up, θ
// counter-clockwise from the x axis.
#ifndef AMLOC_ENGINE_COMMON_POSE_H_
#define AMLOC_ENGINE_COMMON_POSE_H_

#include <cmath>

namespace amloc {

inline constexpr double kPi = 3.14159265358979323846;
inline constexpr double kTwoPi = 2.0 * kPi;

// Returns `angle` wrapped into [0, 2π).
inline double WrapAngleTwoPi(double angle) {
  double a = std::fmod(angle, kTwoPi);
  if (a < 0) a += kTwoPi;
  return a;
}

// Returns `angle` wrapped into [-π, π).
inline double WrapAngle(double angle) { return WrapAngleTwoPi(angle + kPi) - kPi; }

inline double DegreesToRadians(double deg) { return deg * kPi / 180.0; }
inline double RadiansToDegrees(double rad) { return rad * 180.0 / kPi; }

struct Pose2 {
  double x = 0;
  double y = 0;
  double theta = 0;
};

// Returns the distance in metres between the positions of `a` and `b`.
inline double PositionDistance(const Pose2& a, const Pose2& b) {
  return std::hypot(a.x - b.x, a.y - b.y);
}

// Returns |a.theta - b.theta| on the circle, in radians within [0, π].
inline double HeadingDistance(const Pose2& a, const Pose2& b) {
  return std::fabs(WrapAngle(a.theta - b.theta));
}

// Returns the pose `local` (given in the frame of `frame`) in the frame's parent.
inline Pose2 Compose(const Pose2& frame, const Pose2& local) {
  const double c = std::cos(frame.theta), s = std::sin(frame.theta);
  return {frame.x + c * local.x - s * local.y, frame.y + s * local.x + c * local.y,
          WrapAngle(frame.theta + local.theta)};
}

// Returns the inverse of the rigid transform `p`: Compose(p, Inverse(p)) is the identity.
inline Pose2 Inverse(const Pose2& p) {
  const double c = std::cos(p.theta), s = std::sin(p.theta);
  return {-c * p.x - s * p.y, s * p.x - c * p.y, WrapAngle(-p.theta)};
}

// Returns the pose `b` in the frame of the pose `a` (both in one parent frame).
inline Pose2 Relative(const Pose2& a, const Pose2& b) {
  const double c = std::cos(a.theta), s = std::sin(a.theta);
  const double dx = b.x - a.x, dy = b.y - a.y;
  return {c * dx + s * dy, -s * dx + c * dy, WrapAngle(b.theta - a.theta)};
}

}  // namespace amloc

#endif  // AMLOC_ENGINE_COMMON_POSE_H_
