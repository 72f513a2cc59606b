#include "engine/io/belief_io.h"

#include <catch2/catch.hpp>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <utility>

#include "engine/io/npy.h"
#include "tests/support/files.h"
#include "tests/support/temp_dir.h"

namespace amloc {
namespace {

using test::ReadBytes;
using test::TempDir;
using test::WriteBytes;

Belief MakeBelief() {
  const GridGeometry g = GridGeometry::Create(1.5, -2.25, 0.1, 7, 5, 8).value();
  Belief b(g);
  for (int it = 0; it < 8; ++it) {
    for (int iy = 0; iy < 5; ++iy) {
      for (int ix = 0; ix < 7; ++ix) b.At(it, iy, ix) = 1e-3f * (1 + it * 35 + iy * 7 + ix);
    }
  }
  return b;
}

TEST_CASE("belief round-trips through .npy and its JSON sidecar") {
  TempDir dir;
  const Belief b = MakeBelief();
  BeliefMetadata meta;
  meta.map_to_world = {1.0, 2.0, 0.5};
  meta.map_file = "maps/office.yaml";
  meta.extra = {{"step", 3}, {"note", "after scan 3"}};
  const std::string path = dir.File("b.npy");
  REQUIRE(SaveBelief(path, b, meta).ok());
  REQUIRE(std::filesystem::exists(dir.File("b.json")));
  CHECK_FALSE(std::filesystem::exists(dir.File("b.json.tmp")));

  const nlohmann::json j = nlohmann::json::parse(ReadBytes(dir.File("b.json")));
  CHECK(j["nx"] == 7);
  CHECK(j["ny"] == 5);
  CHECK(j["ntheta"] == 8);
  CHECK(j["shape"] == nlohmann::json::array({8, 5, 7}));
  CHECK(j["version"] == 2);
  CHECK(j["origin_x_m"].get<double>() == 1.5);
  CHECK(j["origin_y_m"].get<double>() == -2.25);
  CHECK(j["xy_res_m"].get<double>() == 0.1);
  CHECK(j["theta_res_rad"].get<double>() == b.geometry().theta_res());
  CHECK_THAT(j["angle_convention"].get<std::string>(), Catch::Contains("k*2*pi/ntheta"));
  CHECK(j["map_to_world"]["yaw_rad"].get<double>() == 0.5);
  CHECK(j["map_file"] == "maps/office.yaml");
  CHECK(j["array"] == "b.npy");
  CHECK(j["extra"]["step"] == 3);

  Result<LoadedBelief> r = LoadBelief(path);
  REQUIRE(r.ok());
  const Belief& back = r.value().belief;
  const GridGeometry& g = back.geometry();
  CHECK(g.nx() == 7);
  CHECK(g.ny() == 5);
  CHECK(g.ntheta() == 8);
  CHECK(g.origin_x() == 1.5);
  CHECK(g.origin_y() == -2.25);
  CHECK(g.xy_res() == 0.1);
  for (int it = 0; it < 8; ++it) {
    for (int iy = 0; iy < 5; ++iy) {
      CHECK(std::memcmp(back.Row(it, iy), b.Row(it, iy), 7 * sizeof(float)) == 0);
    }
  }
  CHECK(r.value().metadata.map_to_world.x == 1.0);
  CHECK(r.value().metadata.map_to_world.y == 2.0);
  CHECK(r.value().metadata.map_to_world.theta == 0.5);
  CHECK(r.value().metadata.map_file == "maps/office.yaml");
  CHECK(r.value().metadata.extra == meta.extra);
}

TEST_CASE("a version-1 sidecar, whose keys had no unit suffixes, still loads") {
  TempDir dir;
  const std::string path = dir.File("b.npy");
  BeliefMetadata meta;
  meta.map_to_world = {1.0, 2.0, 0.5};
  REQUIRE(SaveBelief(path, MakeBelief(), meta).ok());
  nlohmann::json j = nlohmann::json::parse(ReadBytes(dir.File("b.json")));
  j["version"] = 1;
  for (const auto& [now, before] :
       {std::pair{"origin_x_m", "origin_x"}, std::pair{"origin_y_m", "origin_y"},
        std::pair{"xy_res_m", "xy_res"}, std::pair{"theta_res_rad", "theta_res"}}) {
    j[before] = j[now];
    j.erase(now);
  }
  j["map_to_world"] = {{"x", 1.0}, {"y", 2.0}, {"yaw", 0.5}};
  WriteBytes(dir.File("b.json"), j.dump());
  Result<LoadedBelief> r = LoadBelief(path);
  REQUIRE(r.ok());
  CHECK(r.value().belief.geometry().origin_x() == 1.5);
  CHECK(r.value().belief.geometry().xy_res() == 0.1);
  CHECK(r.value().metadata.map_to_world.theta == 0.5);
  j["xy_res"] = -0.1;
  WriteBytes(dir.File("b.json"), j.dump());
  r = LoadBelief(path);
  REQUIRE_FALSE(r.ok());
  CHECK(r.error().field == "xy_res");
}

TEST_CASE("belief sidecar path replaces the extension") {
  CHECK(BeliefSidecarPath("run/b.npy") == "run/b.json");
  CHECK(BeliefSidecarPath("b") == "b.json");
}

TEST_CASE("belief whose array shape differs from the sidecar is refused") {
  TempDir dir;
  const std::string path = dir.File("b.npy");
  REQUIRE(SaveBelief(path, MakeBelief(), {}).ok());
  std::vector<float> wrong(8 * 5 * 6, 0.01f);
  REQUIRE(WriteNpy(path, wrong.data(), {8, 5, 6}).ok());
  Result<LoadedBelief> r = LoadBelief(path);
  REQUIRE_FALSE(r.ok());
  CHECK(r.error().file == path);
  CHECK(r.error().field == "shape");
  CHECK_THAT(r.error().message, Catch::Contains("(8, 5, 6)") && Catch::Contains("(8, 5, 7)"));
}

TEST_CASE("belief with NaN, infinite or negative values is refused") {
  TempDir dir;
  const std::string path = dir.File("b.npy");
  for (float bad : {std::nanf(""), INFINITY, -1e-6f}) {
    Belief b = MakeBelief();
    b.At(2, 3, 4) = bad;
    REQUIRE(SaveBelief(path, b, {}).ok());
    Result<LoadedBelief> r = LoadBelief(path);
    REQUIRE_FALSE(r.ok());
    CHECK(r.error().file == path);
    CHECK(r.error().field == "data");
    CHECK_THAT(r.error().message, Catch::Contains("theta 2, y 3, x 4"));
  }
}

TEST_CASE("belief sidecar faults name the sidecar and the field") {
  TempDir dir;
  const std::string path = dir.File("b.npy");
  const std::string sidecar = dir.File("b.json");
  REQUIRE(SaveBelief(path, MakeBelief(), {}).ok());
  const nlohmann::json good = nlohmann::json::parse(ReadBytes(sidecar));

  SECTION("a field missing, ill-typed, refused by the grid or inconsistent") {
    // Each fault: a sidecar field and its new value (null: the field is removed).
    const std::pair<std::string, nlohmann::json> faults[] = {{"nx", nullptr},
                                                             {"xy_res_m", "ten centimetres"},
                                                             {"xy_res_m", -0.1},
                                                             {"theta_res_rad", 0.1}};
    for (const auto& [field, value] : faults) {
      INFO(field << " = " << value);
      test::WriteJsonWithField(sidecar, good, field, value);
      Result<LoadedBelief> r = LoadBelief(path);
      REQUIRE_FALSE(r.ok());
      CHECK(r.error().file == sidecar);
      CHECK(r.error().field == field);
    }
  }
  SECTION("not JSON") {
    WriteBytes(sidecar, "{\"nx\": 7,");
    Result<LoadedBelief> r = LoadBelief(path);
    REQUIRE_FALSE(r.ok());
    CHECK(r.error().file == sidecar);
  }
  SECTION("missing sidecar") {
    std::filesystem::remove(sidecar);
    Result<LoadedBelief> r = LoadBelief(path);
    REQUIRE_FALSE(r.ok());
    CHECK(r.error().file == sidecar);
  }
}

}  // namespace
}  // namespace amloc
