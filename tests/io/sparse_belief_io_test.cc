// Sparse belief files: what is saved reads back bit for bit, and every fault of
// the sidecar or the array names the file and the field.
#include "engine/io/sparse_belief_io.h"

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>
#include <string>
#include <tuple>
#include <utility>

#include "tests/support/files.h"
#include "tests/support/temp_dir.h"

namespace amloc {
namespace {

using test::ReadBytes;
using test::TempDir;
using test::WriteBytes;

// Two tiles of 4 × 4 cells × 3 headings on a 10 × 9 grid, the second at its edge.
SparseBeliefData MakeSparse() {
  SparseBeliefData b;
  b.geometry = GridGeometry::Create(-1.5, 2.0, 0.25, 10, 9, 3).value();
  b.tile_size = 4;
  b.tiles = {{0, 4}, {8, 8}};
  for (int k = 0; k < 2 * 3 * 16; ++k) b.values.push_back(1e-3f * static_cast<float>(k % 17));
  b.remainder = 0.25;
  b.remainder_cells = 70 * 3;
  return b;
}

TEST_CASE("a sparse belief round-trips through .npy and its JSON sidecar") {
  TempDir dir;
  const std::string path = dir.File("s.npy");
  BeliefMetadata meta;
  meta.map_to_world = {1.0, -2.0, 0.25};
  meta.map_file = "maps/campus.yaml";
  meta.extra = {{"step", 9}};
  const SparseBeliefData b = MakeSparse();
  REQUIRE(SaveSparseBelief(path, b, meta).ok());
  CHECK(IsSparseBeliefFile(path).value());

  const LoadedSparseBelief loaded = LoadSparseBelief(path).value();
  const SparseBeliefData& r = loaded.belief;
  CHECK(r.geometry.nx() == 10);
  CHECK(r.geometry.ny() == 9);
  CHECK(r.geometry.ntheta() == 3);
  CHECK(r.geometry.origin_x() == -1.5);
  CHECK(r.tile_size == 4);
  REQUIRE(r.tiles.size() == 2);
  CHECK(r.tiles[1].ix == 8);
  CHECK(r.tiles[1].iy == 8);
  CHECK(r.values == b.values);
  CHECK(r.remainder == 0.25);
  CHECK(r.remainder_cells == 210);
  CHECK(loaded.metadata.map_file == "maps/campus.yaml");
  CHECK(loaded.metadata.map_to_world.theta == 0.25);
  CHECK(loaded.metadata.extra["step"] == 9);
  const nlohmann::json j = nlohmann::json::parse(ReadBytes(dir.File("s.json")));
  CHECK(j["format"] == "amloc-sparse-belief");
  CHECK(j["shape"] == nlohmann::json({2, 3, 4, 4}));
}

TEST_CASE("a sparse belief's faults name the file and the field") {
  TempDir dir;
  const std::string path = dir.File("s.npy");
  const std::string sidecar = dir.File("s.json");
  REQUIRE(SaveSparseBelief(path, MakeSparse(), {}).ok());
  const nlohmann::json good = nlohmann::json::parse(ReadBytes(sidecar));

  // Each fault: a sidecar field, its new value (null: removed), the field blamed.
  const std::tuple<std::string, nlohmann::json, std::string> faults[] = {
      {"tiles", nlohmann::json::array({{0, 4}, {0, 4}}), "tiles[1]"},   // repeated
      {"tiles", nlohmann::json::array({{0, 4}, {2, 8}}), "tiles[1]"},   // off the lattice
      {"tiles", nlohmann::json::array({{0, 4}, {12, 8}}), "tiles[1]"},  // outside the grid
      {"tiles", nlohmann::json::array({{0, 4}}), "shape"},  // one tile, two in the array
      {"tiles", nullptr, "tiles"},
      {"tile_size", 0, "tile_size"},
      {"remainder", -0.5, "remainder"},
      {"remainder_cells", nullptr, "remainder_cells"},
      {"ny", nullptr, "ny"},
  };
  for (const auto& [field, value, blamed] : faults) {
    INFO(field << " = " << value);
    test::WriteJsonWithField(sidecar, good, field, value);
    Result<LoadedSparseBelief> r = LoadSparseBelief(path);
    REQUIRE_FALSE(r.ok());
    CHECK(r.error().field == blamed);
    CHECK(r.error().file == (blamed == "shape" ? path : sidecar));
  }
  SECTION("a dense belief's sidecar is not a sparse one") {
    nlohmann::json j = good;
    j["format"] = "amloc-belief";
    WriteBytes(sidecar, j.dump());
    CHECK_FALSE(IsSparseBeliefFile(path).value());
    CHECK(LoadSparseBelief(path).error().field == "format");
  }
}

}  // namespace
}  // namespace amloc
