// An 8-bit RGB raster: map cells to draw, or a figure's pixels once drawn (figure.h), written
// out as PNG. Pixel (x, y) has x to the right and y downwards from the top-left
// corner, as in the file; setting pixels outside the image does nothing.
#ifndef AMLOC_ENGINE_IO_PNG_IMAGE_H_
#define AMLOC_ENGINE_IO_PNG_IMAGE_H_

#include <cstdint>
#include <string>
#include <vector>

#include "engine/common/status.h"

namespace amloc {

struct Rgb {
  std::uint8_t r = 0, g = 0, b = 0;
  bool operator==(const Rgb& o) const { return r == o.r && g == o.g && b == o.b; }
  bool operator!=(const Rgb& o) const { return !(*this == o); }
};

inline constexpr Rgb kWhite{255, 255, 255};
inline constexpr Rgb kBlack{0, 0, 0};

class RgbImage {
 public:
  RgbImage() = default;
  // An image of `width` × `height` pixels (negative sizes count as 0) set to `fill`.
  RgbImage(int width, int height, Rgb fill = kWhite);

  int width() const { return width_; }
  int height() const { return height_; }
  // Row-major RGB bytes, top row first: 3·width·height values.
  const std::vector<std::uint8_t>& pixels() const { return pixels_; }

  // Returns whether (x, y) lies inside the image.
  bool Contains(int x, int y) const { return x >= 0 && y >= 0 && x < width_ && y < height_; }
  // Returns the colour of pixel (x, y), which must lie inside the image.
  Rgb Get(int x, int y) const;
  // Sets pixel (x, y) when it lies inside the image.
  void SetPixel(int x, int y, Rgb c);

 private:
  int width_ = 0, height_ = 0;
  std::vector<std::uint8_t> pixels_;
};

// Writes `image` to `path` as an 8-bit RGB PNG, atomically; errors name the file.
Status WritePng(const std::string& path, const RgbImage& image);

}  // namespace amloc

#endif  // AMLOC_ENGINE_IO_PNG_IMAGE_H_
