// Helpers for map tests: the map fixtures and writers for small image and YAML files.
#ifndef AMLOC_TESTS_MAP_TEST_FILES_H_
#define AMLOC_TESTS_MAP_TEST_FILES_H_

#include <cstdint>
#include <string>
#include <vector>

#include "engine/map/occupancy_map.h"

namespace amloc::test {

// Short names of the cell states, for tables of expected cells.
inline constexpr CellState kF = CellState::kFree;
inline constexpr CellState kO = CellState::kOccupied;
inline constexpr CellState kU = CellState::kUnknown;

// Returns the path of a file in tests/data/maps.
std::string MapFixture(const std::string& name);

// A PNG to write: `samples` top row first, `bit_depth` bits per sample (16-bit
// samples as values 0..65535), `color_type` a PNG_COLOR_TYPE_* value.
struct PngSpec {
  int width = 0;
  int height = 0;
  int color_type = 0;
  int bit_depth = 8;
  std::vector<int> samples;               // width·height·channels values
  std::vector<std::uint8_t> palette_rgb;  // for palette images: 3 bytes an entry
  std::vector<std::uint8_t> trns;         // palette alpha, one byte an entry
};

// Returns an 8-bit spec of `width` × `height` pixels of `color_type` with `samples`.
PngSpec MakePng(int width, int height, int color_type, std::vector<int> samples);

// Returns an 8-bit spec of `width` × `height` pixels whose sample i is (i · step) mod 256.
PngSpec PatternPng(int width, int height, int color_type, int step);

// Writes `spec` as a PNG file with libpng; returns false on failure.
bool WritePng(const std::string& path, const PngSpec& spec);

// Returns `values` (0..65535) as big-endian 16-bit samples, as in a PGM of maxval > 255.
std::string BigEndian16(const std::vector<int>& values);

// Returns a map_server YAML text for `image` with the usual thresholds plus `extra` lines.
std::string RosYaml(const std::string& image, const std::string& extra = "");

}  // namespace amloc::test

#endif  // AMLOC_TESTS_MAP_TEST_FILES_H_
