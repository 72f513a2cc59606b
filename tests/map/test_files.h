// Helpers for map tests: a scratch folder and writers for small image files.
#ifndef AMLOC_TESTS_MAP_TEST_FILES_H_
#define AMLOC_TESTS_MAP_TEST_FILES_H_

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace amloc::testing {

// A fresh temporary folder, removed with its contents on destruction.
class ScratchDir {
 public:
  ScratchDir();
  ~ScratchDir();
  ScratchDir(const ScratchDir&) = delete;
  ScratchDir& operator=(const ScratchDir&) = delete;

  // Returns the path of `name` inside the folder.
  std::string Path(const std::string& name) const;
  // Writes `bytes` to `name` and returns its path.
  std::string Write(const std::string& name, const std::string& bytes) const;
  // Writes raw bytes to `name` and returns its path.
  std::string WriteBytes(const std::string& name, const std::vector<std::uint8_t>& bytes) const;

 private:
  std::filesystem::path dir_;
};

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

// Writes `spec` as a PNG file with libpng; returns false on failure.
bool WritePng(const std::string& path, const PngSpec& spec);

// Returns a map_server YAML text for `image` with the usual thresholds plus `extra` lines.
std::string RosYaml(const std::string& image, const std::string& extra = "");

}  // namespace amloc::testing

#endif  // AMLOC_TESTS_MAP_TEST_FILES_H_
