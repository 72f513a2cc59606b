// ROS map_server maps: orientation, thresholds, negate, modes, alpha, and every
// malformed description.
#include "engine/map/map_loader.h"

#include <png.h>

#include <catch2/catch.hpp>
#include <string>
#include <utility>

#include "tests/map/test_files.h"
#include "tests/support/refusals.h"
#include "tests/support/temp_dir.h"
#include "tests/support/value_of.h"

namespace amloc {
namespace {

using test::BigEndian16;
using test::CheckRefused;
using test::kAnyLine;
using test::kF;
using test::kO;
using test::kU;
using test::MakePng;
using test::MapFixture;
using test::PngSpec;
using test::RosYaml;
using test::TempDir;
using test::ValueOf;
using test::WritePng;

// Writes a one-row 8-bit binary PGM with `values`.
std::string WriteRowPgm(const TempDir& dir, const std::string& name,
                        const std::vector<int>& values) {
  std::string bytes = "P5 " + std::to_string(values.size()) + " 1 255\n";
  for (int v : values) bytes.push_back(static_cast<char>(v));
  return dir.Write(name, bytes);
}

// Returns the states of row `r` of `map` (row 0 is the lowest y).
std::vector<CellState> Row(const OccupancyMap& map, int r) {
  std::vector<CellState> row;
  for (int c = 0; c < map.width; ++c) row.push_back(map.At(c, r));
  return row;
}

// Returns row 0 of the ROS map the YAML file at `yaml_path` describes (fails the test on error).
std::vector<CellState> RosRow0(const std::string& yaml_path) {
  return Row(ValueOf(LoadRosMap(yaml_path)), 0);
}

TEST_CASE("ROS map: geometry and top image row is the highest y", "[map][ros]") {
  const OccupancyMap m = ValueOf(LoadRosMap(MapFixture("small.yaml")));
  CHECK(m.width == 4);
  CHECK(m.height == 3);
  CHECK(m.resolution == 0.5);
  CHECK(m.origin_x == 1.0);
  CHECK(m.origin_y == -2.0);
  CHECK(m.origin_yaw == 0.0);
  CHECK(m.source == MapFixture("small.yaml"));
  // The bottom image row (254 0 205 254) is row 0; 205: p = 0.19608 > free_thresh 0.196.
  CHECK(Row(m, 0) == std::vector<CellState>{kF, kO, kU, kF});
  CHECK(Row(m, 1) == std::vector<CellState>{kF, kF, kF, kF});
  // Image top row (0 254 254 205) is row 2.
  CHECK(Row(m, 2) == std::vector<CellState>{kO, kF, kF, kU});
  CHECK(m.At(-1, 0) == kU);
  CHECK(m.At(4, 0) == kU);
}

TEST_CASE("ROS map: negate inverts occupancy, image path may be absolute", "[map][ros]") {
  TempDir dir;
  // Bottom row 254 0 205 254: negated, p = v/255 → occupied, free, occupied (0.804), occupied.
  const std::vector<CellState> negated = {kO, kF, kO, kO}, plain = {kF, kO, kU, kF};
  const std::pair<std::string, std::vector<CellState>> cases[] = {
      {"1", negated}, {"true", negated}, {"0", plain}, {"false", plain}};
  for (const auto& [negate, want] : cases) {
    INFO("negate: " << negate);
    const std::string yaml =
        dir.Write("neg.yaml", RosYaml(MapFixture("small.pgm"), "negate: " + negate + "\n"));
    CHECK(RosRow0(yaml) == want);
  }
}

TEST_CASE("ROS map: thresholds are strict inequalities on p = (255 - v) / 255", "[map][ros]") {
  TempDir dir;
  // p: 1, 0.902, 0.898, 0.498, 0.102, 0.098, 0.
  WriteRowPgm(dir, "row.pgm", {0, 25, 26, 128, 229, 230, 255});
  const std::string yaml = dir.Write(
      "t.yaml",
      "image: row.pgm\nresolution: 1\norigin: [0, 0, 0]\noccupied_thresh: 0.9\nfree_thresh: 0.1\n");
  CHECK(RosRow0(yaml) == std::vector<CellState>{kO, kO, kU, kU, kU, kF, kF});
}

TEST_CASE("ROS map: raw mode reads percent occupancy, above 100 unknown", "[map][ros]") {
  TempDir dir;
  WriteRowPgm(dir, "raw.pgm", {0, 19, 20, 50, 65, 66, 100, 101, 255});
  for (const std::string negate : {"0", "1"}) {  // Negation does not apply to raw values.
    const std::string yaml =
        dir.Write("raw.yaml", RosYaml("raw.pgm", "mode: raw\nnegate: " + negate + "\n"));
    CHECK(RosRow0(yaml) == std::vector<CellState>{kF, kF, kU, kU, kU, kO, kO, kU, kU});
  }
}

TEST_CASE("ROS map: trinary and scale agree, transparent pixels are unknown", "[map][ros]") {
  TempDir dir;
  // (gray, alpha): free opaque, free transparent, occupied transparent, occupied half.
  const PngSpec spec = MakePng(4, 1, PNG_COLOR_TYPE_GRAY_ALPHA, {255, 255, 255, 0, 0, 0, 0, 128});
  REQUIRE(WritePng(dir.File("ga.png"), spec));
  for (const std::string mode : {"trinary", "scale"}) {
    const std::string yaml = dir.Write("ga.yaml", RosYaml("ga.png", "mode: " + mode + "\n"));
    CHECK(RosRow0(yaml) == std::vector<CellState>{kF, kU, kU, kO});
  }
  // Without a mode field the default is trinary.
  CHECK(RosRow0(dir.Write("d.yaml", RosYaml("ga.png"))) == std::vector<CellState>{kF, kU, kU, kO});
}

TEST_CASE("ROS map: RGBA PNG averages the colour channels", "[map][ros][png]") {
  const OccupancyMap m = ValueOf(LoadRosMap(MapFixture("small_rgba.yaml")));
  REQUIRE(m.width == 3);
  REQUIRE(m.height == 2);
  // Top image row → row 1: white, black, transparent.
  CHECK(Row(m, 1) == std::vector<CellState>{kF, kO, kU});
  // Bottom image row → row 0: mean 169.3 (p 0.336), mean 85 (p 0.667), mean 220 (p 0.137).
  CHECK(Row(m, 0) == std::vector<CellState>{kU, kO, kF});
}

// Loads a one-row map from `spec` written as a PNG.
std::vector<CellState> LoadPngRow(const PngSpec& spec) {
  TempDir dir;
  REQUIRE(WritePng(dir.File("img.png"), spec));
  const OccupancyMap m = ValueOf(LoadRosMap(dir.Write("img.yaml", RosYaml("img.png"))));
  REQUIRE(m.height == 1);
  return Row(m, 0);
}

TEST_CASE("ROS map: PNG colour types and bit depths are normalised", "[map][ros][png]") {
  PngSpec spec;
  spec.height = 1;
  SECTION("16-bit gray is scaled, not gamma-corrected") {
    spec.width = 4;
    spec.color_type = PNG_COLOR_TYPE_GRAY;
    spec.bit_depth = 16;
    // 8-bit equivalents 255, 0, 205 (p 0.196 > 0.196), 210 (p 0.176: free).
    spec.samples = {65535, 0, 205 * 257, 210 * 257};
    CHECK(LoadPngRow(spec) == std::vector<CellState>{kF, kO, kU, kF});
  }
  SECTION("1-bit gray") {
    spec.width = 3;
    spec.color_type = PNG_COLOR_TYPE_GRAY;
    spec.bit_depth = 1;
    spec.samples = {1, 0, 1};
    CHECK(LoadPngRow(spec) == std::vector<CellState>{kF, kO, kF});
  }
  SECTION("RGB 16-bit") {
    spec.width = 2;
    spec.color_type = PNG_COLOR_TYPE_RGB;
    spec.bit_depth = 16;
    spec.samples = {65535, 65535, 65535, 65535, 0, 0};  // white; mean 85 → occupied
    CHECK(LoadPngRow(spec) == std::vector<CellState>{kF, kO});
  }
  SECTION("palette with a transparent entry") {
    spec.width = 4;
    spec.color_type = PNG_COLOR_TYPE_PALETTE;
    spec.bit_depth = 8;
    spec.palette_rgb = {0, 0, 0, 255, 255, 255, 128, 128, 128, 255, 255, 255};
    spec.trns = {255, 255, 255, 0};  // entry 3 is transparent white
    spec.samples = {1, 0, 2, 3};
    CHECK(LoadPngRow(spec) == std::vector<CellState>{kF, kO, kU, kU});
  }
}

TEST_CASE("ROS map: 16-bit and ASCII PGM", "[map][ros][pgm]") {
  TempDir dir;
  SECTION("P5 maxval 65535, big-endian") {
    dir.Write("img.pgm", "P5\n# sixteen bits\n3 1\n65535\n" + BigEndian16({65535, 0, 205 * 257}));
  }
  SECTION("P2 with comments and maxval 15") {
    dir.Write("img.pgm", "P2\n# comment\n3 # width\n1\n15\n15 0 # comment in data\n 12\n");
  }
  // P2 12/15 → 204 (p 0.2): unknown; P5 205·257 → 205: unknown.
  CHECK(RosRow0(dir.Write("img.yaml", RosYaml("img.pgm"))) == std::vector<CellState>{kF, kO, kU});
}

TEST_CASE("ROS map: malformed descriptions name the file, line and field", "[map][ros][errors]") {
  TempDir dir;
  WriteRowPgm(dir, "ok.pgm", {0, 255});
  const std::string th = "occupied_thresh: 0.65\nfree_thresh: 0.196\n";
  const std::string head = "image: ok.pgm\nresolution: 0.1\norigin: [0, 0, 0]\n";
  CheckRefused(
      dir, "bad.yaml",
      {
          {"missing image", "resolution: 0.1\norigin: [0, 0, 0]\n" + th, 0, "image", "missing"},
          {"missing resolution", "image: ok.pgm\norigin: [0, 0, 0]\n" + th, 0, "resolution",
           "missing"},
          {"missing origin", "image: ok.pgm\nresolution: 0.1\n" + th, 0, "origin", "missing"},
          {"missing occupied_thresh", head + "free_thresh: 0.196\n", 0, "occupied_thresh",
           "missing"},
          {"missing free_thresh", head + "occupied_thresh: 0.65\n", 0, "free_thresh", "missing"},
          {"empty resolution", "image: ok.pgm\nresolution:\norigin: [0, 0, 0]\n" + th, 2,
           "resolution", "no value"},
          {"text resolution", "image: ok.pgm\nresolution: fine\norigin: [0, 0, 0]\n" + th, 2,
           "resolution", "number"},
          {"negative resolution", "image: ok.pgm\nresolution: -0.1\norigin: [0, 0, 0]\n" + th, 2,
           "resolution", "positive"},
          {"zero resolution", "image: ok.pgm\nresolution: 0\norigin: [0, 0, 0]\n" + th, 2,
           "resolution", "positive"},
          {"infinite resolution", "image: ok.pgm\nresolution: .inf\norigin: [0, 0, 0]\n" + th, 2,
           "resolution", "finite"},
          {"list resolution", "image: ok.pgm\nresolution: [1]\norigin: [0, 0, 0]\n" + th, 2,
           "resolution", "number"},
          {"short origin", "image: ok.pgm\nresolution: 0.1\norigin: [0, 0]\n" + th, 3, "origin",
           "three"},
          {"scalar origin", "image: ok.pgm\nresolution: 0.1\norigin: 5\n" + th, 3, "origin",
           "three"},
          {"text in origin", "image: ok.pgm\nresolution: 0.1\norigin: [0, x, 0]\n" + th, 3,
           "origin", "number"},
          {"occupied above 1", head + "occupied_thresh: 1.5\nfree_thresh: 0.196\n", 4,
           "occupied_thresh", "[0, 1]"},
          {"free below 0", head + "occupied_thresh: 0.65\nfree_thresh: -0.1\n", 5, "free_thresh",
           "[0, 1]"},
          {"free not below occupied", head + "occupied_thresh: 0.5\nfree_thresh: 0.5\n", 5,
           "free_thresh", "less than"},
          {"negate 2", head + th + "negate: 2\n", 6, "negate", "0, 1"},
          {"negate text", head + th + "negate: maybe\n", 6, "negate", "0, 1"},
          {"unknown mode", head + th + "mode: fancy\n", 6, "mode", "trinary, scale or raw"},
          {"image list", "image: [a, b]\nresolution: 0.1\norigin: [0, 0, 0]\n" + th, 1, "image",
           "file name"},
          {"missing image file", "image: nowhere.pgm\nresolution: 0.1\norigin: [0, 0, 0]\n" + th, 1,
           "image", "nowhere.pgm"},
          {"not a mapping", "- image\n- resolution\n", 1, "", "mapping"},
          {"empty file", "", 0, "", "mapping"},
          {"syntax error", "image: ok.pgm\nresolution: 0.1\norigin: [0, 0, 0\n" + th, kAnyLine, "",
           "syntax"},  // yaml-cpp reports where it noticed the unclosed list
          {"bad indentation", "image: ok.pgm\nresolution: 0.1\n  origin: [0, 0, 0]\n" + th, 3, "",
           "syntax"},
      },
      LoadRosMap);
}

TEST_CASE("ROS map: a broken image is reported at the image field", "[map][ros][errors]") {
  TempDir dir;
  dir.Write("img.pgm", "P5\n4 4\n255\nab");  // 2 of 16 bytes
  const std::string yaml =
      dir.Write("m.yaml", "# header\n" + RosYaml("img.pgm"));  // image on line 2
  const Result<OccupancyMap> r = LoadRosMap(yaml);
  REQUIRE_FALSE(r.ok());
  INFO(r.error().ToString());
  CHECK(r.error().file == yaml);
  CHECK(r.error().line == 2);
  CHECK(r.error().field == "image");
  CHECK(r.error().message.find(dir.File("img.pgm")) != std::string::npos);
  CHECK(r.error().message.find("truncated") != std::string::npos);
}

TEST_CASE("ROS map: a missing YAML file is an error", "[map][ros][errors]") {
  const Result<OccupancyMap> r = LoadRosMap("/nonexistent/amloc/map.yaml");
  REQUIRE_FALSE(r.ok());
  CHECK(r.error().file == "/nonexistent/amloc/map.yaml");
}

TEST_CASE("LoadMap chooses the loader by extension", "[map]") {
  CHECK(LoadMap(MapFixture("small.yaml")).ok());
  const Result<OccupancyMap> wean = LoadMap(MapFixture("wean_crop.dat"));
  REQUIRE(wean.ok());
  CHECK(wean.value().width == 22);
  const Result<OccupancyMap> other = LoadMap(MapFixture("small.pgm"));
  REQUIRE_FALSE(other.ok());
  CHECK(other.error().message.find("unknown map format") != std::string::npos);
}

}  // namespace
}  // namespace amloc
