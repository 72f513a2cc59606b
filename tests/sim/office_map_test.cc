// The office reproduces the paper's ambiguity (§4.1): from the corridor and the
// doorways every office looks the same, and without its furniture the floor is
// point-symmetric, so only a robot that enters an office can tell where it is.
// With AMLOC_OFFICE_MAP=DIR/office_vN (a map without its .yaml) the same checks
// run on a generated variant (maps/make_maps.py --office-variant N).
#include <yaml-cpp/yaml.h>

#include <catch2/catch.hpp>
#include <cmath>
#include <cstdlib>
#include <string>
#include <vector>

#include "engine/sensor/sensor_rig.h"
#include "engine/sim/range_sim.h"
#include "tests/sim/sim_test_util.h"

namespace amloc {
namespace {

struct Box {
  double x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  bool Contains(double x, double y) const { return x >= x0 && x < x1 && y >= y0 && y < y1; }
};

struct Room {
  std::string name;
  Box interior, screen;
  double door_x = 0, door_y = 0;
};

// Returns the office map's path without ".yaml": the bundled one, or AMLOC_OFFICE_MAP.
std::string OfficeStem() {
  const char* variant = std::getenv("AMLOC_OFFICE_MAP");
  return variant != nullptr ? variant : std::string(AMLOC_MAPS_DIR) + "/office";
}

std::shared_ptr<const OccupancyMap> OfficeMap() {
  Result<OccupancyMap> map = LoadMap(OfficeStem() + ".yaml");
  REQUIRE(map.ok());
  return std::make_shared<OccupancyMap>(std::move(map).value());
}

Box ReadBox(const YAML::Node& node) {
  return Box{node[0].as<double>(), node[1].as<double>(), node[2].as<double>(),
             node[3].as<double>()};
}

std::vector<Room> OfficeRooms(Box* corridor) {
  const YAML::Node doc = YAML::LoadFile(OfficeStem() + ".rooms.yaml");
  *corridor = ReadBox(doc["corridor"]);
  std::vector<Room> rooms;
  for (const YAML::Node& node : doc["rooms"]) {
    rooms.push_back(Room{node["name"].as<std::string>(), ReadBox(node["box"]),
                         ReadBox(node["screen"]), node["door"][0].as<double>(),
                         node["door"][1].as<double>()});
  }
  return rooms;
}

// Returns `map` with every occupied pixel inside an office, except its screen, made free.
OccupancyMap WithoutFurniture(const OccupancyMap& map, const std::vector<Room>& rooms) {
  OccupancyMap empty = map;
  for (int row = 0; row < map.height; ++row) {
    for (int col = 0; col < map.width; ++col) {
      const double x = map.origin_x + (col + 0.5) * map.resolution;
      const double y = map.origin_y + (row + 0.5) * map.resolution;
      for (const Room& room : rooms) {
        if (room.interior.Contains(x, y) && !room.screen.Contains(x, y)) {
          empty.cells[static_cast<std::size_t>(row) * map.width + col] = CellState::kFree;
        }
      }
    }
  }
  return empty;
}

// Returns how many of the ring's noise-free readings at `robot` differ between the maps.
int DifferingReadings(const OccupancyMap& a, const OccupancyMap& b, const SensorRig& ring,
                      const Pose2& robot, double max_range) {
  int differing = 0;
  for (const BeamMount& beam : ring.beams) {
    const Pose2 sensor = SensorWorldPose(robot, beam.mount);
    differing += TrueSonarRange(a, sensor, beam.cone_width, max_range) !=
                 TrueSonarRange(b, sensor, beam.cone_width, max_range);
  }
  return differing;
}

TEST_CASE("No pose in the corridor or a doorway sees an office's furniture") {
  const auto map = OfficeMap();
  Box corridor;
  const std::vector<Room> rooms = OfficeRooms(&corridor);
  REQUIRE(rooms.size() == 12);
  const OccupancyMap empty = WithoutFurniture(*map, rooms);
  const SonarRingSpec spec;
  const SensorRig ring = MakeSonarRing(spec);
  const double margin = 0.3;  // the robot's radius and a little
  // The ring repeats every 15°, so three headings cover the corridor at 5° steps.
  int poses = 0, seen = 0;
  for (double x = corridor.x0 + margin; x <= corridor.x1 - margin; x += 0.1) {
    for (double y = corridor.y0 + margin; y <= corridor.y1 - margin + 1e-9; y += 0.2) {
      for (double deg : {0.0, 5.0, 10.0}) {
        ++poses;
        seen += DifferingReadings(*map, empty, ring, Pose2{x, y, DegreesToRadians(deg)},
                                  spec.max_range) > 0;
      }
    }
  }
  for (const Room& room : rooms) {  // standing in the doorway, at 1° steps
    for (double dx : {-0.15, 0.0, 0.15}) {
      for (int deg = 0; deg < 15; ++deg) {
        ++poses;
        seen += DifferingReadings(*map, empty, ring,
                                  Pose2{room.door_x + dx, room.door_y, DegreesToRadians(deg)},
                                  spec.max_range) > 0;
      }
    }
  }
  INFO(poses << " poses");
  CHECK(poses > 6000);
  CHECK(seen == 0);
  // Past the screen every office shows its furniture (the comparison can tell).
  for (const Room& room : rooms) {
    INFO("office " << room.name);
    const double cx = (room.interior.x0 + room.interior.x1) / 2;
    const double cy = (room.interior.y0 + room.interior.y1) / 2;
    CHECK(DifferingReadings(*map, empty, ring, Pose2{cx, cy, 0.0}, spec.max_range) > 0);
  }
}

TEST_CASE("Without its furniture the office floor is point-symmetric") {
  const auto map = OfficeMap();
  Box corridor;
  const OccupancyMap empty = WithoutFurniture(*map, OfficeRooms(&corridor));
  int asymmetric = 0;
  for (int row = 0; row < empty.height; ++row) {
    for (int col = 0; col < empty.width; ++col) {
      asymmetric += empty.At(col, row) != empty.At(empty.width - 1 - col, empty.height - 1 - row);
    }
  }
  CHECK(asymmetric == 0);
  // The furniture breaks the symmetry: that is what an office visit reveals.
  int furnished = 0;
  for (int row = 0; row < map->height; ++row) {
    for (int col = 0; col < map->width; ++col) {
      furnished += map->At(col, row) != map->At(map->width - 1 - col, map->height - 1 - row);
    }
  }
  CHECK(furnished > 0);
}

}  // namespace
}  // namespace amloc
