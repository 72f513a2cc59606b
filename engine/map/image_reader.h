// Decoding the raster images that ROS map_server maps point to: PGM (P5 binary
// and P2 ASCII, 8 or 16 bits) and PNG (any colour type and bit depth).
#ifndef AMLOC_ENGINE_MAP_IMAGE_READER_H_
#define AMLOC_ENGINE_MAP_IMAGE_READER_H_

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "engine/common/status.h"

namespace amloc {

// Images larger than this many pixels are refused (a 16384 × 16384 map).
inline constexpr std::int64_t kMaxImagePixels = std::int64_t{1} << 28;

// An 8-bit image, top row first, channels interleaved: 1 gray, 2 gray+alpha,
// 3 RGB, 4 RGBA. Deeper samples are scaled to 0..255.
struct Image {
  int width = 0;
  int height = 0;
  int channels = 0;
  std::vector<std::uint8_t> pixels;  // size width·height·channels

  // Returns whether the last channel is alpha.
  bool has_alpha() const { return channels == 2 || channels == 4; }
  // Returns sample `channel` of pixel (col, row), row 0 being the top row.
  std::uint8_t At(int col, int row, int channel) const {
    return pixels[(static_cast<std::size_t>(row) * width + col) * channels + channel];
  }
};

// Returns the image in the PGM or PNG file at `path` (chosen by its magic bytes), or
// an error naming the file and what is wrong with it.
Result<Image> ReadImage(const std::string& path);

// Returns the image in a binary (P5) or ASCII (P2) PGM file, maxval up to 65535.
Result<Image> ReadPgm(const std::string& path);

// Returns the image in a PNG file (gray, gray+alpha, RGB, RGBA or palette; 1–16 bits).
Result<Image> ReadPng(const std::string& path);

}  // namespace amloc

#endif  // AMLOC_ENGINE_MAP_IMAGE_READER_H_
