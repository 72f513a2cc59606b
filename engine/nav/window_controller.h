// Path following with the dynamic window approach on live sonar readings: the
// controller that executes an active-navigation decision. The readings of the
// last few scans become obstacle points (each reading an arc of points at its
// range across its sonar's cone, since the echo may come from anywhere in it;
// max-range and unread sonars give none), kept in the odometry frame so they
// stay put while the robot moves between scans; every control step they are
// taken into the current robot frame and the dynamic window picks (v, ω) toward
// the look-ahead waypoint of the path.
//
// A sonar reads the nearest echo anywhere in its cone, so an arc at that range
// also puts points where there is nothing: across a door, one cone that holds a
// jamb closes the opening. But every echo also says that its cone is empty up to
// its range. Points that lie inside another echo's cone, nearer than it, are
// therefore dropped (free-space carving): as the robot moves, the cones of later
// scans open the door that earlier arcs closed, and the true jamb, which no
// cone sees past, stays. Where the bumper stopped the robot (an obstacle up
// close between two cones, which neither sonar sees) a contact point is kept.
//
// A sonar also reads short now and then (crosstalk, a random echo): an arc up
// close where there is nothing, which no later echo carves when the sonars
// ahead see nothing within their range, and which would hold the robot for as
// long as the scan is kept. A wall repeats: another sonar or a later scan puts
// points beside it. So a point of an older scan counts only where a point of
// another reading lies within kConfirmRadius; the newest scan's points count at
// once.
#ifndef AMLOC_ENGINE_NAV_WINDOW_CONTROLLER_H_
#define AMLOC_ENGINE_NAV_WINDOW_CONTROLLER_H_

#include <deque>
#include <memory>
#include <string>
#include <vector>

#include "engine/nav/dynamic_window.h"
#include "engine/sensor/sensor_rig.h"

namespace amloc {

// The obstacle points of the most recent sonar scans, in the odometry frame.
class SonarObstacleMemory {
 public:
  // Keeps the points of the last `scans_kept` scans of `rig`, `points_per_reading`
  // spread evenly across each cone (1: on its axis); readings at or beyond
  // `max_range` − 1 cm (no echo) give none. Points of older scans need another
  // reading's point within `confirm_radius` (0: every point counts).
  SonarObstacleMemory(const SensorRig& rig, double max_range, int scans_kept = 6,
                      int points_per_reading = 5, double confirm_radius = kConfirmRadius);

  // Adds the readings `ranges` (one per beam of the rig; negative = not read)
  // taken at the odometry pose `odom`, dropping the oldest scan when full.
  void AddScan(const std::vector<double>& ranges, const Pose2& odom);
  // Adds a bumper contact at `bearing` (robot frame) of the disc of `radius` at
  // the odometry pose `odom`: a sure obstacle (no echo carves it), kept for the
  // next kContactScansKept scans. Up close, an obstacle between two sonars'
  // cones is seen by neither.
  void AddContact(const Pose2& odom, double bearing, double radius);
  // Returns every kept point that no kept echo carves away, and the contacts, in
  // the frame of the robot at odometry pose `odom`.
  std::vector<ObstaclePoint> InRobotFrame(const Pose2& odom) const;

  static constexpr int kContactScansKept = 20;
  // Metres: a point of an older scan counts where another reading put one this near.
  static constexpr double kConfirmRadius = 0.15;

  // An echo carves a point nearer than its range less this (metres: range noise)…
  static constexpr double kCarveRangeMargin = 0.1;
  // …and inside its cone narrowed by this on each side (radians).
  static constexpr double kCarveAngleMargin = 0.0175;

 private:
  struct Echo {
    Pose2 sensor;  // odometry frame
    double range = 0;
    double half_cone = 0;
  };
  struct Scan {
    // Odometry frame; points_per_reading_ per reading, in reading order.
    std::vector<ObstaclePoint> points;
    std::vector<Echo> echoes;
  };
  struct Contact {
    ObstaclePoint point;  // odometry frame
    int scans_left = 0;
  };
  // Recomputes carved_ from scans_: the points no echo carves, of the newest
  // scan or confirmed.
  void Carve();

  std::vector<BeamMount> beams_;
  double max_range_;
  int scans_kept_;
  int points_per_reading_;
  double confirm_radius_;
  std::deque<Scan> scans_;
  std::vector<ObstaclePoint> carved_;  // odometry frame: the points that survive
  std::vector<Contact> contacts_;
};

struct WindowFollowerParams {
  DynamicWindowParams window;
  double reach_distance = 0.25;  // metres: the last waypoint closer than this is reached
  double look_ahead = 0.6;       // metres: aim at the first waypoint at least this far
};

// Returns a controller that follows `waypoints` (odometry frame) with the dynamic
// window over the points of `obstacles` (shared with whoever adds the scans),
// braking to stop at the last waypoint.
// Bumper contacts the simulator reports go into `obstacles` too.
std::unique_ptr<Controller> MakeWindowPathController(std::vector<Pose2> waypoints,
                                                     std::shared_ptr<SonarObstacleMemory> obstacles,
                                                     const WindowFollowerParams& params);

}  // namespace amloc

#endif  // AMLOC_ENGINE_NAV_WINDOW_CONTROLLER_H_
