#include "engine/sim/robot_simulator.h"

#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include "engine/app/simulate_run.h"
#include "engine/log/log_reader.h"
#include "engine/sim/controllers.h"
#include "engine/sim/robot_commands.h"
#include "sim_test_util.h"

namespace amloc {
namespace {

// Parses the lines of a run with the project's log parser.
std::vector<LogRecord> ParseAll(const std::vector<std::string>& lines) {
  std::vector<LogRecord> records;
  LogStats stats;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    Result<std::optional<LogRecord>> parsed =
        ParseLogLine(lines[i], LogFormat::kCarmen, "sim", static_cast<int>(i + 1), stats);
    INFO(lines[i]);
    REQUIRE(parsed.ok());
    if (parsed.value()) records.push_back(*parsed.value());
  }
  return records;
}

// An independent sonar: march every ray of the cone (0.25° apart) in 5 mm steps
// until a pixel is not free.
double MarchedSonarRange(const OccupancyMap& map, const Pose2& sensor, double cone,
                         double max_range) {
  double best = max_range;
  constexpr int kRays = 60;
  for (int i = 0; i <= kRays; ++i) {
    const double angle = sensor.theta - cone / 2 + cone * i / kRays;
    for (double t = 0; t < best; t += 0.005) {
      const double x = sensor.x + t * std::cos(angle) - map.origin_x;
      const double y = sensor.y + t * std::sin(angle) - map.origin_y;
      const int col = static_cast<int>(std::floor(x / map.resolution));
      const int row = static_cast<int>(std::floor(y / map.resolution));
      if (map.At(col, row) != CellState::kFree) {
        best = t;
        break;
      }
    }
  }
  return best;
}

SimConfig Quiet(Pose2 start) {
  SimConfig config;
  config.start = start;
  config.sonar_noise = RangeNoise::None();
  config.odometry = OdometryError::None();
  return config;
}

TEST_CASE("Noise-free sonar readings agree with an independent ray march from the true poses") {
  auto map = test::RepoMap("office");
  auto sim = RobotSimulator::Create(map, Quiet(Pose2{3.0, 5.15, 0.0}));
  REQUIRE(sim.ok());
  sim.value()->SetController(MakeWanderController(5));
  const std::vector<LogRecord> records = ParseAll(test::RunFor(*sim.value(), 40.0));
  const SonarRecord* sonar = nullptr;
  int compared = 0, hits = 0;
  for (const LogRecord& record : records) {
    if (const auto* s = std::get_if<SonarRecord>(&record)) sonar = s;
    const auto* truth = std::get_if<TruePoseRecord>(&record);
    if (truth == nullptr || sonar == nullptr) continue;
    REQUIRE(sonar->ranges.size() == 24);
    CHECK(sonar->cone_angle == Approx(DegreesToRadians(15)).margin(1e-6));
    for (std::size_t k = 0; k < sonar->ranges.size(); ++k) {
      const Pose2 pose = Compose(truth->truth, sonar->sensor_poses[k]);
      const double expected = MarchedSonarRange(*map, pose, sonar->cone_angle, 6.5);
      // Angular sampling differs (1° vs 0.25°), so allow a few centimetres.
      INFO("sonar " << k << " at " << pose.x << ", " << pose.y << ", " << pose.theta);
      CHECK(sonar->ranges[k] == Approx(expected).margin(0.04));
      ++compared;
      hits += expected < 6.5;
    }
    sonar = nullptr;
  }
  CHECK(compared == 80 * 24);
  CHECK(hits > compared / 2);
}

TEST_CASE("The sonar ring's mounts are the B21's, in the robot frame") {
  auto sim = RobotSimulator::Create(test::RepoMap("corridor"), Quiet(Pose2{5, 2.25, 0}));
  REQUIRE(sim.ok());
  const std::vector<LogRecord> records = ParseAll(test::RunFor(*sim.value(), 0.5));
  const auto* sonar = std::get_if<SonarRecord>(&records[records.size() - 2]);
  REQUIRE(sonar != nullptr);
  REQUIRE(sonar->sensor_poses.size() == 24);
  CHECK(sonar->sensor_poses[6].x == Approx(0.0).margin(1e-4));
  CHECK(sonar->sensor_poses[6].y == Approx(0.25).margin(1e-4));
  CHECK(sonar->sensor_poses[6].theta == Approx(kPi / 2).margin(1e-5));
  // Standing still across the corridor's centre line: sonar 6 (left) reads the
  // north wall 2.25 − 0.25 m away, sonar 18 (right) the south wall.
  CHECK(sonar->ranges[6] == Approx(2.0).margin(0.02));
  CHECK(sonar->ranges[18] == Approx(2.0).margin(0.02));
}

TEST_CASE("The robot never touches a wall over long runs of every controller") {
  struct Case {
    const char* map;
    Pose2 start;
    int controller;  // 0 wander, 1 wall-follow right, 2 wall-follow left
  };
  const Case cases[] = {{"office", {3.0, 5.15, 0.3}, 0},
                        {"hallway_grid", {0.8, 0.8, 0.0}, 0},
                        {"hallway_loop", {0.8, 5.0, 1.0}, 1},
                        {"office", {12.0, 5.15, 0.0}, 2},
                        {"corridor", {11.0, 2.0, 2.0}, 0}};
  for (const Case& c : cases) {
    auto map = test::RepoMap(c.map);
    SimConfig config;
    config.start = c.start;
    config.seed = 11;
    auto created = RobotSimulator::Create(map, config);
    REQUIRE(created.ok());
    RobotSimulator& sim = *created.value();
    if (c.controller == 0) {
      sim.SetController(MakeWanderController(3));
    } else {
      WallFollowParams params;
      params.right_hand = c.controller == 1;
      sim.SetController(MakeWallFollowController(params));
    }
    int poses = 0;
    while (sim.time() < 600.0) {
      sim.Step();
      const Pose2& p = sim.truth();
      ++poses;
      if (!test::DiscIsFree(*map, p.x, p.y, config.robot.radius - 1e-6)) {
        FAIL("collision in " << c.map << " at t=" << sim.time() << " (" << p.x << ", " << p.y
                             << ")");
      }
    }
    INFO(c.map << " controller " << c.controller);
    CHECK(poses == 12000);
    CHECK(sim.stats().distance_m > 60.0);  // it really moves
    CHECK(sim.stats().min_clearance_m >= config.robot.radius);
  }
}

TEST_CASE("Waypoints are visited and a seed repeats the run exactly") {
  auto map = test::RepoMap("office");
  SimConfig config;
  config.start = Pose2{3.0, 5.15, 0.0};
  config.seed = 9;
  const auto run = [&](std::uint64_t seed) {
    config.seed = seed;
    auto sim = RobotSimulator::Create(map, config);
    REQUIRE(sim.ok());
    sim.value()->SetController(MakeWaypointController(
        {{6, 5.15, 0}, {6, 6.75, 0}, {4.55, 6.75, 0}, {4.55, 8.0, 0}}, false));
    std::vector<std::string> lines = test::RunFor(*sim.value(), 30.0);
    CHECK(sim.value()->controller_finished());
    CHECK(PositionDistance(sim.value()->truth(), Pose2{4.55, 8.0, 0}) < 0.25);  // past B's screen
    return lines;
  };
  const std::vector<std::string> a = run(9), b = run(9), c = run(10);
  CHECK(a == b);
  CHECK(a != c);
}

// Drives straight on at 0.3 m/s and keeps the bumper bearings it is told.
class StraightOn : public Controller {
 public:
  Velocity Command(const ControlContext& context) override {
    if (context.bump_bearing) bumps.push_back(*context.bump_bearing);
    return {0.3, 0};
  }
  std::string Describe() const override { return "straight on"; }
  std::vector<double> bumps;
};

TEST_CASE("Without the velocity filter the bumper stops the robot and says where it touched") {
  // In the corridor (free y ∈ [0, 4.5]) facing the south wall 30° off head-on.
  SimConfig config = Quiet(Pose2{5, 1.0, DegreesToRadians(-60)});
  auto sim = RobotSimulator::Create(test::RepoMap("corridor"), config);
  REQUIRE(sim.ok());
  sim.value()->SetVelocityFilter(false);
  auto controller = std::make_unique<StraightOn>();
  const StraightOn* straight = controller.get();
  sim.value()->SetController(std::move(controller));
  test::RunFor(*sim.value(), 10.0);
  CHECK(sim.value()->stats().emergency_stops > 0);
  CHECK(sim.value()->truth().y >= config.robot.radius);  // stopped at the wall, not in it
  REQUIRE(!straight->bumps.empty());
  // The wall's nearest point lies 30° to the right of the heading.
  for (double bearing : straight->bumps) CHECK(RadiansToDegrees(bearing) == Approx(-30).margin(8));
}

TEST_CASE("Odometry drifts from the truth only by its noise") {
  auto map = test::RepoMap("corridor");
  for (bool noisy : {false, true}) {
    SimConfig config = Quiet(Pose2{1.0, 2.25, 0.0});
    if (noisy) config.odometry = OdometryError{};
    auto sim = RobotSimulator::Create(map, config);
    REQUIRE(sim.ok());
    sim.value()->SetController(MakeWaypointController({{21, 2.25, 0}, {21, 3.5, 0}}, false));
    test::RunFor(*sim.value(), 60.0);
    const Pose2 odom = sim.value()->odom(), truth = sim.value()->truth();
    // Odometry starts at 0, 0, 0 where the truth starts at 1, 2.25, 0.
    const double error = std::hypot(odom.x + 1.0 - truth.x, odom.y + 2.25 - truth.y);
    INFO("noisy " << noisy << " error " << error);
    if (noisy) {
      CHECK(error > 0.005);
      CHECK(error < 1.5);
    } else {
      CHECK(error < 1e-6);
      CHECK(std::fabs(WrapAngle(odom.theta - truth.theta)) < 1e-9);
    }
  }
}

TEST_CASE("Sensor noise: specular misses read max range, others stay in range") {
  SimRandom rng(3);
  RangeNoise noise = RangeNoise::Sonar();
  noise.miss_prob = 0.2;
  int at_max = 0;
  for (int i = 0; i < 10000; ++i) {
    const double r = NoisyRange(2.0, 6.5, noise, rng);
    REQUIRE(r >= noise.min_range);
    REQUIRE(r <= 6.5);
    at_max += r == 6.5;
  }
  CHECK(at_max == Approx(0.2 * 10000).margin(150));  // random readings never hit 6.5 exactly
  RangeNoise none = RangeNoise::None();
  CHECK(NoisyRange(2.0, 6.5, none, rng) == 2.0);
}

TEST_CASE("Remote commands: parse, read one sonar, go to a relative point, stop") {
  CHECK(ParseRobotCommand("SONAR 5").ok());
  CHECK(ParseRobotCommand("goto 1.5 -0.5").value().kind == RobotCommand::Kind::kGoTo);
  CHECK(ParseRobotCommand("# a comment").value().kind == RobotCommand::Kind::kNone);
  CHECK_FALSE(ParseRobotCommand("SONAR -1").ok());
  CHECK_FALSE(ParseRobotCommand("SONAR 1.5").ok());
  CHECK_FALSE(ParseRobotCommand("GOTO 1").ok());
  CHECK_FALSE(ParseRobotCommand("VEL a b").ok());
  const Result<RobotCommand> backwards = ParseRobotCommand("VEL -1 0");
  REQUIRE_FALSE(backwards.ok());
  CHECK(backwards.error().field == "v");
  CHECK(backwards.error().message == "must be >= 0 m/s, got -1");
  CHECK_FALSE(ParseRobotCommand("FLY 1 2").ok());

  auto sim = RobotSimulator::Create(test::RepoMap("corridor"), Quiet(Pose2{5, 2.25, 0}));
  REQUIRE(sim.ok());
  RobotSimulator& s = *sim.value();
  CHECK(AnswerRobotCommand("SONAR 24", 7, s) ==
        "# ERROR client:7: k: no sonar 24; the ring has 0 to 23");
  CHECK(AnswerRobotCommand("SONAR 3", 8, s) == "# OK SONAR 3");
  CHECK(AnswerRobotCommand("GOTO 2 1", 9, s).rfind("# OK GOTO", 0) == 0);
  std::vector<LogRecord> records = ParseAll(test::RunFor(s, 0.5));
  const auto* sonar = std::get_if<SonarRecord>(&records[records.size() - 2]);
  REQUIRE(sonar != nullptr);
  for (std::size_t k = 0; k < 24; ++k) CHECK((sonar->ranges[k] > 0) == (k == 3));
  test::RunFor(s, 15.0);
  CHECK(s.controller_finished());
  CHECK(PositionDistance(s.truth(), Pose2{7, 3.25, 0}) < 0.25);
  // The next scan reads the whole ring again.
  records = ParseAll(test::RunFor(s, 15.5));
  sonar = std::get_if<SonarRecord>(&records[records.size() - 2]);
  REQUIRE(sonar != nullptr);
  CHECK(std::count_if(sonar->ranges.begin(), sonar->ranges.end(), [](double r) { return r > 0; }) ==
        24);
  CHECK(AnswerRobotCommand("VEL 0.3 0", 10, s) == "# OK VEL 0.300 0.000");
  test::RunFor(s, 18.0);
  CHECK(s.truth().x > 7.3);
  CHECK(AnswerRobotCommand("STOP", 11, s) == "# OK STOP");
  test::RunFor(s, 20.0);
  const Pose2 stopped = s.truth();
  test::RunFor(s, 22.0);
  CHECK(PositionDistance(stopped, s.truth()) < 1e-9);
}

TEST_CASE("Start poses are checked and parsed") {
  SimConfig config;
  config.start = Pose2{0.05, 0.05, 0};  // against the corridor's corner
  CHECK_FALSE(RobotSimulator::Create(test::RepoMap("corridor"), config).ok());
  CHECK(ParsePose("1,2,3", "--start").value().theta == 3.0);
  CHECK_FALSE(ParsePose("1", "--start").ok());
  CHECK(ParsePoints("1,2 3,4;5,6", "--waypoints").value().size() == 3);
  CHECK_FALSE(ParsePoints("1,2,3", "--waypoints").ok());
}

}  // namespace
}  // namespace amloc
