#include <png.h>

#include <catch2/catch.hpp>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "engine/io/belief_picture.h"
#include "engine/io/colormap.h"
#include "engine/io/png_image.h"
#include "tests/support/files.h"
#include "tests/support/temp_dir.h"

namespace amloc {
namespace {

using test::ReadBytes;
using test::TempDir;

// A PNG decoded by libpng's simplified reader (independent of our writer).
struct Decoded {
  bool ok = false;
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgb;
  Rgb At(int x, int y) const {
    const std::uint8_t* p = &rgb[(static_cast<std::size_t>(y) * width + x) * 3];
    return {p[0], p[1], p[2]};
  }
};

Decoded DecodePng(const std::string& path) {
  Decoded d;
  png_image image;
  std::memset(&image, 0, sizeof image);
  image.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_file(&image, path.c_str())) return d;
  image.format = PNG_FORMAT_RGB;
  d.rgb.resize(PNG_IMAGE_SIZE(image));
  if (!png_image_finish_read(&image, nullptr, d.rgb.data(), 0, nullptr)) return d;
  d.ok = true;
  d.width = static_cast<int>(image.width);
  d.height = static_cast<int>(image.height);
  return d;
}

// Saves `image` under $AMLOC_IO_TEST_OUT when set, for looking at by eye.
void MaybeKeep(const RgbImage& image, const std::string& name) {
  if (const char* out = std::getenv("AMLOC_IO_TEST_OUT"))
    WritePng(std::string(out) + "/" + name, image);
}

// A hand-built grid map of nx × ny cells whose border ring is occupied.
GridMap BorderMap(int nx, int ny, int ntheta) {
  GridMap m;
  m.geometry = GridGeometry::Create(0, 0, 0.1, nx, ny, ntheta).value();
  m.free = AlignedBuffer<std::uint8_t>(m.geometry.slice_stride());
  for (int iy = 1; iy + 1 < ny; ++iy) {
    for (int ix = 1; ix + 1 < nx; ++ix) m.free[iy * m.geometry.row_stride() + ix] = 1;
  }
  m.free_cells = static_cast<std::size_t>(nx - 2) * (ny - 2);
  return m;
}

TEST_CASE("PNG written and re-read with libpng has the size and pixel colours drawn") {
  TempDir dir;
  RgbImage image(37, 21, {10, 20, 30});
  image.SetPixel(5, 4, {255, 0, 0});
  image.SetPixel(7, 5, {255, 0, 0});
  image.SetPixel(36, 20, {0, 255, 0});
  image.SetPixel(40, 40, {1, 2, 3});  // clipped, no effect
  const std::string path = dir.File("x.png");
  REQUIRE(WritePng(path, image).ok());
  CHECK_FALSE(std::filesystem::exists(path + ".tmp"));
  const std::string bytes = ReadBytes(path);
  REQUIRE(bytes.size() > 26);
  CHECK(bytes.compare(0, 8, "\x89PNG\r\n\x1a\n") == 0);
  CHECK(bytes[24] == 8);  // bit depth
  CHECK(bytes[25] == 2);  // colour type RGB

  const Decoded d = DecodePng(path);
  REQUIRE(d.ok);
  CHECK(d.width == 37);
  CHECK(d.height == 21);
  CHECK(d.At(0, 0) == Rgb{10, 20, 30});
  CHECK(d.At(5, 4) == Rgb{255, 0, 0});
  CHECK(d.At(7, 5) == Rgb{255, 0, 0});
  CHECK(d.At(8, 5) == Rgb{10, 20, 30});
  CHECK(d.At(7, 6) == Rgb{10, 20, 30});
  CHECK(d.At(36, 20) == Rgb{0, 255, 0});
  CHECK(d.rgb == image.pixels());
}

TEST_CASE("PNG writer errors name the file") {
  TempDir dir;
  const std::string path = dir.File("no_such_dir/x.png");
  Status s = WritePng(path, RgbImage(4, 4));
  REQUIRE_FALSE(s.ok());
  CHECK(s.error().file == path);
  CHECK_FALSE(WritePng(dir.File("empty.png"), RgbImage()).ok());
}

// Returns the colour at the centre of cell (ix, iy) of a belief picture.
Rgb CellColour(const RgbImage& image, const MapLayout& layout, int ix, int iy) {
  int px = 0, py = 0;
  layout.CellCentre(ix, iy, &px, &py);
  return image.Get(px, py);
}

TEST_CASE("belief picture puts a delta belief's darkest block at its cell, top row = highest y") {
  const int nx = 10, ny = 6, scale = 8;
  const GridMap map = BorderMap(nx, ny, 4);
  Belief b(map.geometry);
  b.At(2, 1, 3) = 1.0f;  // θ bin 2, row iy = 1, column ix = 3
  BeliefPictureOptions options;
  options.scale = scale;
  MapLayout layout;
  Result<Figure> r = RenderBeliefPicture(b, map, options, &layout);
  REQUIRE(r.ok());
  const RgbImage image = r.value().Rasterize();
  REQUIRE(layout.scale == scale);
  REQUIRE(image.width() > nx * scale + layout.left);  // margins for the axes and colorbar
  MaybeKeep(image, "delta.png");
  // Every pixel of the map area: cell (3, 1), the second row from the bottom, is
  // the ramp's darkest colour; other free cells white, the border grey.
  for (int y = 0; y < ny * scale; ++y) {
    for (int x = 0; x < nx * scale; ++x) {
      const int ix = x / scale, iy = ny - 1 - y / scale;
      const Rgb expected = !map.IsFree(ix, iy)    ? kPictureObstacle
                           : (ix == 3 && iy == 1) ? RampColor(1)
                                                  : kWhite;
      if (image.Get(layout.left + x, layout.top + y) != expected) FAIL("pixel " << x << ", " << y);
    }
  }
  int px = 0, py = 0;
  layout.CellCentre(3, 1, &px, &py);
  CHECK(px == layout.left + 28);
  CHECK(py == layout.top + 36);

  options.scale = 0;  // automatic: the map's longer side near 800 pixels
  REQUIRE(RenderBeliefPicture(b, map, options, &layout).ok());
  CHECK(layout.scale * nx == 800);
}

TEST_CASE("belief picture colours on a log scale and reduces θ by max or sum") {
  const GridMap map = BorderMap(12, 8, 4);
  Belief b(map.geometry);
  for (int it = 0; it < 4; ++it) b.At(it, 2, 2) = 0.1f;  // spread over θ: sum 0.4, max 0.1
  b.At(0, 5, 8) = 0.3f;                                  // one heading: sum 0.3, max 0.3
  b.At(0, 4, 5) = 0.003f;                                // 100× below the max-peak
  BeliefPictureOptions options;
  options.scale = 4;
  MapLayout layout;
  const RgbImage max_image = RenderBeliefPicture(b, map, options, &layout).value().Rasterize();
  CHECK(CellColour(max_image, layout, 8, 5) == RampColor(1));
  CHECK(CellColour(max_image, layout, 2, 2) == RampColor(1 + std::log10(0.1 / 0.3) / 4));
  CHECK(CellColour(max_image, layout, 5, 4) == RampColor(0.5));  // 2 of 4 decades below
  options.reduction = ThetaReduction::kSum;
  const RgbImage sum_image = RenderBeliefPicture(b, map, options, &layout).value().Rasterize();
  CHECK(CellColour(sum_image, layout, 2, 2) == RampColor(1));
  CHECK(CellColour(sum_image, layout, 8, 5) == RampColor(1 + std::log10(0.3 / 0.4) / 4));
  CHECK(CellColour(sum_image, layout, 6, 6) == kWhite);
}

TEST_CASE("the colour ramp darkens evenly from pale to deep") {
  const auto lightness = [](Rgb c) { return 0.2126 * c.r + 0.7152 * c.g + 0.0722 * c.b; };
  double previous = 256;
  for (int i = 0; i <= 20; ++i) {
    const double l = lightness(RampColor(i / 20.0));
    CHECK(l < previous);
    previous = l;
  }
  CHECK(lightness(RampColor(0)) > 200);
  CHECK(lightness(RampColor(1)) < 80);
}

TEST_CASE("belief picture draws truth and estimate markers in the grid frame") {
  const GridMap map = BorderMap(20, 12, 8);
  Belief b(map.geometry);
  b.At(0, 6, 10) = 1.0f;
  BeliefPictureOptions options;
  options.scale = 10;
  options.truth = Pose2{0.55, 0.35, 0.0};         // centre of cell (5, 3), heading +x
  options.estimate = Pose2{1.45, 0.85, kPi / 2};  // centre of cell (14, 8), heading +y
  options.caption = "update 1";
  MapLayout layout;
  const RgbImage image = RenderBeliefPicture(b, map, options, &layout).value().Rasterize();
  MaybeKeep(image, "markers.png");
  const int radius = 15;  // max(6, 1.5·scale)
  // Truth centre at (55, (12 − 3.5)·10 = 85) in the map area; its tick runs to the right.
  const int tx = layout.left + 55, ty = layout.top + 85;
  CHECK(image.Get(tx + radius, ty) == kPictureTruth);
  CHECK(image.Get(tx, ty - radius) == kPictureTruth);
  CHECK(image.Get(tx + 2 * radius - 5, ty) == kPictureTruth);
  CHECK(image.Get(tx - 2 * radius + 5, ty) != kPictureTruth);
  // Estimate centre at (145, 35); heading +y points up the image.
  const int ex = layout.left + 145, ey = layout.top + 35;
  CHECK(image.Get(ex - radius, ey) == kPictureEstimate);
  CHECK(image.Get(ex, ey - 2 * radius + 5) == kPictureEstimate);
  CHECK(image.Get(ex, ey + radius + 5) != kPictureEstimate);
}

TEST_CASE("belief picture writes its caption in black above the map") {
  const GridMap map = BorderMap(30, 12, 4);
  Belief b(map.geometry);
  b.At(0, 6, 10) = 1.0f;
  BeliefPictureOptions options;
  options.scale = 10;
  MapLayout layout;
  // Dark pixels above the map's left half, where the caption stands (the legend is right).
  const auto dark_above = [&](const RgbImage& image) {
    int n = 0;
    for (int y = 0; y + 3 < layout.top; ++y) {  // above the frame's top line
      for (int x = layout.left; x < layout.left + 150; ++x) {
        const Rgb c = image.Get(x, y);
        n += c.r < 80 && c.g < 80 && c.b < 80;
      }
    }
    return n;
  };
  CHECK(dark_above(RenderBeliefPicture(b, map, options, &layout).value().Rasterize()) == 0);
  options.caption = "update 7  ·  H = 3.21 nats";
  CHECK(dark_above(RenderBeliefPicture(b, map, options, &layout).value().Rasterize()) > 100);
}

TEST_CASE("belief picture refuses a map of another size") {
  const GridMap map = BorderMap(10, 6, 4);
  const GridGeometry other = GridGeometry::Create(0, 0, 0.1, 11, 6, 4).value();
  Result<Figure> r = RenderBeliefPicture(Belief(other), map);
  REQUIRE_FALSE(r.ok());
  CHECK(r.error().field == "map");
}

}  // namespace
}  // namespace amloc
