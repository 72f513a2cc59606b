// The dynamic window approach: the arc distance and admissibility on hand-computed
// cases, and closed loops in the simulator with its safe-velocity filter off, so
// only the window keeps the robot off the walls: through a door two robot
// diameters wide, and in front of a wall the sonars see but the path ignores.
#include "engine/nav/dynamic_window.h"

#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <string>
#include <vector>

#include "engine/map/map_loader.h"
#include "engine/nav/window_controller.h"
#include "engine/sim/robot_simulator.h"
#include "tests/support/worlds.h"

namespace amloc {
namespace {

TEST_CASE("arc distance to an obstacle point, by hand") {
  // Straight: the disc's front (radius 0.5) meets (1.5, 0) after 1 m, and (1.5, 0.3)
  // after 1.5 − √(0.5² − 0.3²) = 1.1 m.
  CHECK(ArcDistanceToPoint(0.5, 0, 0.5, {1.5, 0}) == Approx(1.0));
  CHECK(ArcDistanceToPoint(0.5, 0, 0.5, {1.5, 0.3}) == Approx(1.1));
  CHECK(ArcDistanceToPoint(0.5, 0, 0.5, {1.5, 0.6}) == kNoObstacle);  // passes beside
  CHECK(ArcDistanceToPoint(0.5, 0, 0.5, {-1.0, 0}) == kNoObstacle);   // behind
  CHECK(ArcDistanceToPoint(0.0, 1.0, 0.5, {0.6, 0}) == kNoObstacle);  // turning in place
  // Already within the radius: approaching it is blocked at once, leaving it is free.
  CHECK(ArcDistanceToPoint(0.5, 0.3, 0.5, {0.3, 0.2}) == 0);
  CHECK(ArcDistanceToPoint(0.5, 0, 0.5, {-0.3, 0.2}) == kNoObstacle);
  // Inside the 0.5 m margin but outside a 0.25 m body: driving past it is allowed
  // (closest approach 0.3 m straight on), driving into it is not.
  CHECK(ArcDistanceToPoint(0.5, 0, 0.5, {0.3, 0.3}, 0.25) == kNoObstacle);
  CHECK(ArcDistanceToPoint(0.5, 0, 0.5, {0.3, 0.2}, 0.25) == 0);
  CHECK(ArcDistanceToPoint(0.5, 1.0, 0.5, {0.3, -0.3}, 0.25) == kNoObstacle);  // turns away
  CHECK(ArcDistanceToPoint(0.5, -1.0, 0.5, {0.3, -0.3}, 0.25) == 0);           // turns into it
  // A left turn of radius 1 (v = ω = 1) about (0, 1): the point (1, 1) lies on the
  // centre's circle a quarter turn on; a disc of radius 0.2 touches it when the
  // chord between them is 0.2, i.e. acos(1 − 0.2²/2) = acos(0.98) rad earlier.
  const double quarter = kPi / 2 - std::acos(0.98);
  CHECK(ArcDistanceToPoint(1, 1, 0.2, {1, 1}) == Approx(quarter));
  CHECK(ArcDistanceToPoint(1, -1, 0.2, {1, -1}) == Approx(quarter));  // mirrored
  CHECK(ArcDistanceToPoint(1, -1, 0.2, {1, 1}) == kNoObstacle);
}

TEST_CASE("admissible speeds can stop before the obstacle") {
  // 1 m to the obstacle braking at 0.5 m/s²: v ≤ √(2 · 1 · 0.5) = 1 m/s.
  CHECK(AdmissibleSpeed(0.99, 1.0, 0.5));
  CHECK_FALSE(AdmissibleSpeed(1.01, 1.0, 0.5));
  CHECK(AdmissibleSpeed(0.0, 0.0, 0.5));
  CHECK(AdmissibleSpeed(5.0, kNoObstacle, 0.5));
}

TEST_CASE("the window brakes hard when no pair is admissible, and steers round otherwise") {
  RobotSpec robot;  // radius 0.26, 0.5 m/s, 0.8 m/s²
  DynamicWindowParams params;
  params.safety_margin = 0.04;  // disc of 0.3 m
  // A wall across the path 0.4 m ahead: 0.1 m to go, √(2 · 0.1 · 0.8) = 0.4 m/s is
  // the most admissible, below the window [0.46, 0.5] m/s.
  std::vector<ObstaclePoint> wall;
  for (double y = -2; y <= 2; y += 0.05) wall.push_back({0.4, y});
  const DynamicWindowChoice stop =
      ChooseDynamicWindowVelocity({0.5, 0}, wall, {5, 0}, 0.5, robot, params);
  CHECK_FALSE(stop.found);
  CHECK(stop.velocity.v == Approx(0.46));
  // One post straight ahead at 1.5 m and the target beyond it: the window keeps
  // the speed and turns a little off the post.
  const DynamicWindowChoice around =
      ChooseDynamicWindowVelocity({0.5, 0}, {{1.5, 0}}, {5, 0}, 0.5, robot, params);
  CHECK(around.found);
  CHECK(around.admissible > 0);
  CHECK(around.velocity.v > 0.45);
}

TEST_CASE("a crawling robot speeds up toward a wall far ahead instead of circling") {
  RobotSpec robot;  // 0.8 m/s²: the window from 0.02 m/s reaches 0.06 m/s
  DynamicWindowParams params;
  // The hallway's end 1.5 m ahead, its walls 0.8 m either side, the aim 0.8 m ahead.
  std::vector<ObstaclePoint> hallway;
  for (double y = -0.8; y <= 0.8; y += 0.05) hallway.push_back({1.5, y});
  for (double x = -1; x <= 1.5; x += 0.05) {
    hallway.push_back({x, 0.8});
    hallway.push_back({x, -0.8});
  }
  const Velocity crawl{0.02, 0.03};
  // Judged out to the window's top speed for 4 s (0.3 m), every arc is clear of
  // the end wall, and the fastest one toward the aim wins.
  const DynamicWindowChoice faster =
      ChooseDynamicWindowVelocity(crawl, hallway, {0.8, 0}, 0.5, robot, params);
  CHECK(faster.velocity.v == Approx(0.06));
  // Judged out to 2 m at every speed, the slow tight circles that meet nothing in
  // a revolution beat the straight arc that meets the wall, and the robot crawls on.
  params.clearance_horizon_s = 1e9;
  const DynamicWindowChoice crawls =
      ChooseDynamicWindowVelocity(crawl, hallway, {0.8, 0}, 0.5, robot, params);
  CHECK(crawls.velocity.v < 0.03);
}

TEST_CASE("a robot wedged against a wall turns away from it, not back to the target") {
  RobotSpec robot;
  DynamicWindowParams params;
  // A wall ahead and to the right, 0.29 m from the centre at its nearest (inside
  // the 0.31 m margin), meeting the heading at 27°; the target lies straight ahead.
  std::vector<ObstaclePoint> wall;
  for (double x = -1; x <= 2; x += 0.02) wall.push_back({x, -0.29 * std::sqrt(1.25) + 0.5 * x});
  const ObstaclePoint target{0.5, 0};
  const DynamicWindowChoice turn =
      ChooseDynamicWindowVelocity({0, 0}, wall, target, 0.5, robot, params);
  // Every arc forward meets the wall within millimetres, so the robot all but
  // stands and turns left as fast as it can, toward the heading along the wall;
  // facing the target would hold it there.
  CHECK(turn.found);
  CHECK(turn.velocity.v < 0.01);
  CHECK(turn.velocity.w == Approx(robot.max_turn_accel * params.step_s));
  // Turned 30° to the left, it drives off along the wall.
  std::vector<ObstaclePoint> turned;
  const double c = std::cos(kPi / 6), s = std::sin(kPi / 6);
  for (const ObstaclePoint& p : wall) turned.push_back({c * p.x + s * p.y, -s * p.x + c * p.y});
  const ObstaclePoint target_turned{c * target.x + s * target.y, -s * target.x + c * target.y};
  const DynamicWindowChoice drive =
      ChooseDynamicWindowVelocity({0, 0}, turned, target_turned, 0.5, robot, params);
  CHECK(drive.velocity.v > 0);
}

TEST_CASE("a later echo carves the arc points that lie inside its cone, nearer than it") {
  // Two sonars at the origin, 7.5° apart, 15° cones: their cones overlap in 0°…7.5°.
  SensorRig rig;
  rig.beams = {BeamMount{Pose2{0, 0, 0}, DegreesToRadians(15)},
               BeamMount{Pose2{0, 0, DegreesToRadians(7.5)}, DegreesToRadians(15)}};
  SonarObstacleMemory memory(rig, 6.5, 6, 5, /*confirm_radius=*/0);
  memory.AddScan({1.0, -1}, Pose2{});  // an arc of 5 points at 1 m, −7.5° … 7.5°
  CHECK(memory.InRobotFrame(Pose2{}).size() == 5);
  // The second sonar then reads 3 m: nothing is in its cone nearer than that, so
  // the first arc's points at 3.75° and 7.5° cannot be real; its own arc at 3 m,
  // partly inside the first cone but beyond 1 m, stays.
  memory.AddScan({-1, 3.0}, Pose2{});
  const std::vector<ObstaclePoint> points = memory.InRobotFrame(Pose2{});
  CHECK(points.size() == 8);
  int near = 0;
  for (const ObstaclePoint& p : points) {
    if (std::hypot(p.x, p.y) < 1.5) {
      ++near;
      CHECK(p.y < 1e-9);  // only the first arc's points at −7.5°, −3.75° and 0° remain
    }
  }
  CHECK(near == 3);
  // A max-range reading (no echo: maybe a specular miss) carves nothing.
  SonarObstacleMemory missed(rig, 6.5, 6, 5, /*confirm_radius=*/0);
  missed.AddScan({1.0, 6.5}, Pose2{});
  CHECK(missed.InRobotFrame(Pose2{}).size() == 5);
}

TEST_CASE("a point of an older scan counts only where another reading confirms it") {
  // Two sonars 15° apart with 15° cones: their arcs at one range meet at 7.5°.
  SensorRig rig;
  rig.beams = {BeamMount{Pose2{0, 0, 0}, DegreesToRadians(15)},
               BeamMount{Pose2{0, 0, DegreesToRadians(15)}, DegreesToRadians(15)},
               BeamMount{Pose2{0, 0, kPi}, DegreesToRadians(15)}};
  SonarObstacleMemory memory(rig, 6.5, 6, 5);
  // A lone short reading counts while its scan is the newest…
  memory.AddScan({0.4, -1, -1}, Pose2{});
  CHECK(memory.InRobotFrame(Pose2{}).size() == 5);
  // …and not once a scan without it follows: nothing else put a point near it.
  memory.AddScan({-1, -1, -1}, Pose2{});
  CHECK(memory.InRobotFrame(Pose2{}).empty());
  // A wall both front sonars see at 1 m: arcs of points 3.75° (6.5 cm) apart at
  // −7.5° … 7.5° and 7.5° … 22.5°. A point counts where the other arc has one
  // within 0.15 m (8.6°): 0°, 3.75° and 7.5° of the first, 7.5°, 11.25° and 15°
  // of the second; the same arc's own points do not confirm each other.
  memory.AddScan({1.0, 1.0, -1}, Pose2{});
  CHECK(memory.InRobotFrame(Pose2{}).size() == 10);
  memory.AddScan({-1, -1, -1}, Pose2{});
  CHECK(memory.InRobotFrame(Pose2{}).size() == 6);
  // The first sonar sees the wall again from 5 cm further back: its new arc
  // counts at once and confirms the whole of its old one.
  memory.AddScan({1.05, -1, -1}, Pose2{-0.05, 0, 0});
  CHECK(memory.InRobotFrame(Pose2{}).size() == 5 + 3 + 5);
  // The rear sonar's lone reading is confirmed by nothing.
  memory.AddScan({-1, -1, 0.5}, Pose2{});
  const std::vector<ObstaclePoint> points = memory.InRobotFrame(Pose2{});
  CHECK(std::count_if(points.begin(), points.end(),
                      [](const ObstaclePoint& p) { return p.x < 0; }) == 5);
  memory.AddScan({-1, -1, -1}, Pose2{});
  const std::vector<ObstaclePoint> later = memory.InRobotFrame(Pose2{});
  CHECK(std::none_of(later.begin(), later.end(), [](const ObstaclePoint& p) { return p.x < 0; }));
}

TEST_CASE("a bumper contact blocks driving on into it, and is not carved") {
  SensorRig rig;
  rig.beams = {BeamMount{Pose2{0, 0, 0}, DegreesToRadians(15)}};
  SonarObstacleMemory memory(rig, 6.5, 6, 5);
  memory.AddContact(Pose2{}, 0.0, 0.26);  // straight ahead on the rim of the disc
  REQUIRE(memory.InRobotFrame(Pose2{}).size() == 1);
  CHECK(memory.InRobotFrame(Pose2{})[0].x == Approx(0.26));
  memory.AddScan({3.0}, Pose2{});  // an echo at 3 m straight ahead: up close it saw nothing
  CHECK(memory.InRobotFrame(Pose2{}).size() == 1 + 5);
  const RobotSpec robot;
  const DynamicWindowParams params;
  const DynamicWindowChoice on = ChooseDynamicWindowVelocity(
      {0, 0}, memory.InRobotFrame(Pose2{}), {2, 0}, robot.max_speed, robot, params);
  CHECK(on.velocity.v == 0);
  // Turned round, the robot may drive away from it.
  const DynamicWindowChoice away = ChooseDynamicWindowVelocity(
      {0, 0}, memory.InRobotFrame(Pose2{0, 0, kPi}), {2, 0}, robot.max_speed, robot, params);
  CHECK(away.velocity.v > 0);
  for (int i = 0; i < SonarObstacleMemory::kContactScansKept; ++i) memory.AddScan({-1}, Pose2{});
  CHECK(memory.InRobotFrame(Pose2{}).empty());  // forgotten, as are the old echoes
}

// Runs the simulator with the window path controller (safe-velocity filter off)
// for `seconds`, feeding it every sonar scan; returns the simulator.
std::unique_ptr<RobotSimulator> DriveWithWindow(std::shared_ptr<const OccupancyMap> map,
                                                const Pose2& start,
                                                const std::vector<Pose2>& world_waypoints,
                                                double seconds) {
  SimConfig config;
  config.start = start;
  config.odometry = OdometryError::None();
  config.seed = 3;
  Result<std::unique_ptr<RobotSimulator>> created = RobotSimulator::Create(map, config);
  REQUIRE(created.ok());
  std::unique_ptr<RobotSimulator> sim = std::move(created).value();
  // Odometry starts at 0, 0, 0 at the start pose: the waypoints in its frame.
  std::vector<Pose2> waypoints;
  const double c = std::cos(start.theta), s = std::sin(start.theta);
  for (const Pose2& w : world_waypoints) {
    const double dx = w.x - start.x, dy = w.y - start.y;
    waypoints.push_back({c * dx + s * dy, -s * dx + c * dy, 0});
  }
  auto obstacles = std::make_shared<SonarObstacleMemory>(sim->sonar_rig(), config.sonar.max_range);
  WindowFollowerParams params;
  params.window.step_s = config.step_s;
  sim->SetVelocityFilter(false);
  sim->SetController(MakeWindowPathController(waypoints, obstacles, params));
  while (sim->time() < seconds && !sim->controller_finished()) {
    const SimStep step = sim->Step();
    if (step.scan) obstacles->AddScan(step.scan->ranges, sim->odom());
  }
  return sim;
}

// Two 4 m × 6 m rooms (0.05 m pixels) split at x ∈ [4.0, 4.2) by a wall with a
// door 1.05 m wide at y ∈ [2.5, 3.55).
std::shared_ptr<const OccupancyMap> DoorMap() {
  return test::MapFromPixels(170, 122, 0.05, [](int col, int r) {
    const bool border = r == 0 || r == 121 || col == 0 || col == 169;
    const bool wall = col >= 80 && col < 84 && !(r >= 50 && r < 71);
    return border || wall ? '#' : '.';
  });
}

// Returns points 0.2 m apart along the polyline through `corners`.
std::vector<Pose2> Polyline(const std::vector<Pose2>& corners) {
  std::vector<Pose2> path;
  for (std::size_t leg = 0; leg + 1 < corners.size(); ++leg) {
    const Pose2 &a = corners[leg], &b = corners[leg + 1];
    const int steps = static_cast<int>(std::ceil(PositionDistance(a, b) / 0.2));
    for (int i = 1; i <= steps; ++i) {
      const double f = static_cast<double>(i) / steps;
      path.push_back({a.x + f * (b.x - a.x), a.y + f * (b.y - a.y), 0});
    }
  }
  return path;
}

// Returns a diagonal path from (1.2, 1.2) through the door at height `door_y` to
// `goal`, points 0.2 m apart as hill-climbing would give it.
std::vector<Pose2> DoorPath(double door_y, const Pose2& goal) {
  return Polyline({{1.2, 1.2, 0}, {4.1, door_y, 0}, goal});
}

TEST_CASE("the dynamic window drives through a door two robot diameters wide") {
  const Pose2 goal{6.8, 4.8, 0};
  // Through the door 0.1 m off its centre, the path passes the upper jamb's
  // corner with 0.30 m to spare, 4 cm more than the robot's radius.
  const auto sim = DriveWithWindow(DoorMap(), Pose2{1.2, 1.2, 0}, DoorPath(3.13, goal), 90);
  INFO("t = " << sim->time() << " s, at " << sim->truth().x << ", " << sim->truth().y);
  CHECK(sim->controller_finished());
  CHECK(PositionDistance(sim->truth(), goal) < 0.4);
  CHECK(sim->stats().emergency_stops == 0);  // the bumper never had to stop it
}

TEST_CASE("the dynamic window does not follow a path that clips the door's jamb") {
  // 0.15 m off the centre the path passes the jamb's corner 0.25 m away, less
  // than the robot's radius: a blind path follower drives into it.
  const auto sim =
      DriveWithWindow(DoorMap(), Pose2{1.2, 1.2, 0}, DoorPath(3.18, {6.8, 4.8, 0}), 30);
  INFO("at " << sim->truth().x << ", " << sim->truth().y);
  CHECK(sim->stats().emergency_stops == 0);
  CHECK(sim->truth().x > 3.0);  // it drove up to the door
}

TEST_CASE(
    "the dynamic window takes the robot through an office's 0.9 m door and round its screen") {
  Result<OccupancyMap> office = LoadMap(std::string(AMLOC_MAPS_DIR) + "/office.yaml");
  REQUIRE(office.ok());
  const auto map = std::make_shared<const OccupancyMap>(std::move(office).value());
  // Room D: door centred at x 14 (y 6.15-6.3), screen x 13-15 at y 7.2-7.35, the
  // east gap between it and the side wall x 15-15.9.
  struct Case {
    Pose2 start;
    std::vector<Pose2> corners;
  };
  const Case cases[] = {
      {{14.0, 5.0, kPi / 2}, {{14.0, 5.0, 0}, {14.0, 6.75, 0}, {15.45, 6.75, 0}, {15.45, 8.2, 0}}},
      {{11.5, 4.8, 0.0},
       {{11.5, 4.8, 0},
        {13.6, 5.4, 0},
        {14.0, 6.2, 0},
        {14.4, 6.8, 0},
        {15.45, 7.0, 0},
        {15.45, 8.2, 0}}},
  };
  for (const Case& c : cases) {
    const auto sim = DriveWithWindow(map, c.start, Polyline(c.corners), 90);
    INFO("from " << c.start.x << ", " << c.start.y << ": t = " << sim->time() << " s, at "
                 << sim->truth().x << ", " << sim->truth().y);
    CHECK(sim->controller_finished());
    CHECK(PositionDistance(sim->truth(), c.corners.back()) < 0.4);
    CHECK(sim->stats().emergency_stops == 0);
  }
}

TEST_CASE("the dynamic window stops in front of a wall the path does not know") {
  // A corridor 2 m wide and 10 m long (0.05 m pixels), closed at x = 5 by a wall
  // the waypoints ignore (as if missing from the planner's map).
  const auto map = test::MapFromPixels(202, 42, 0.05, [](int col, int r) {
    const bool border = r == 0 || r == 41 || col == 0 || col == 201;
    const bool wall = col >= 100 && col < 104;
    return border || wall ? '#' : '.';
  });
  const auto sim = DriveWithWindow(map, Pose2{1.0, 1.05, 0}, {{9.0, 1.05, 0}}, 30);
  INFO("at " << sim->truth().x << ", " << sim->truth().y);
  CHECK_FALSE(sim->controller_finished());
  CHECK(sim->stats().emergency_stops == 0);
  CHECK(sim->truth().x < 5.0 - RobotSpec{}.radius);
  CHECK(sim->truth().x > 5.0 - 1.0);  // it did drive up to the wall
}

}  // namespace
}  // namespace amloc
