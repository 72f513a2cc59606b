#include "engine/io/plot.h"

#include <catch2/catch.hpp>
#include <cmath>
#include <cstdlib>
#include <string>
#include <vector>

#include "engine/io/bitmap_font.h"
#include "tests/support/files.h"
#include "tests/support/temp_dir.h"

namespace amloc {
namespace {

using test::ReadBytes;
using test::TempDir;

int CountColour(const RgbImage& image, Rgb c) {
  int n = 0;
  for (int y = 0; y < image.height(); ++y) {
    for (int x = 0; x < image.width(); ++x) n += image.Get(x, y) == c;
  }
  return n;
}

TEST_CASE("bitmap font draws glyphs of the documented size") {
  CHECK(TextWidth("", 1) == 0);
  CHECK(TextWidth("1", 1) == 5);
  CHECK(TextWidth("12", 2) == 22);
  RgbImage image(20, 10);
  DrawText(image, 1, 1, "-", kBlack);  // the minus is the middle row of the glyph
  for (int x = 1; x <= 5; ++x) CHECK(image.Get(x, 4) == kBlack);
  CHECK(image.Get(1, 3) == kWhite);
  CHECK(CountColour(image, kBlack) == 5);
  RgbImage lower(20, 10), upper(20, 10);
  DrawText(lower, 0, 0, "ab", kBlack);
  DrawText(upper, 0, 0, "AB", kBlack);
  CHECK(lower.pixels() == upper.pixels());
  RgbImage vertical(10, 20);
  DrawTextVertical(vertical, 1, 10, "-", kBlack);  // a vertical bar at column 1 + 3
  for (int y = 5; y <= 9; ++y) CHECK(vertical.Get(4, y) == kBlack);
  CHECK(CountColour(vertical, kBlack) == 5);
}

TEST_CASE("line plot with bands and log axes renders and writes a PNG") {
  TempDir dir;
  PlotSeries a{
      "active", {1, 2, 5, 10, 20, 50}, {8, 5, 2, 1, 0.5, 0.2}, {1, 1, 0.5, 0.3, 0.2, 0.1}, {}};
  PlotSeries b{"passive", {1, 2, 5, 10, 20, 50}, {9, 8, 6, 4, 3, 2}, {}, Rgb{200, 0, 0}};
  PlotOptions options;
  options.title = "Entropy vs. steps";
  options.x_label = "steps";
  options.y_label = "entropy (nats)";
  options.log_x = true;
  options.log_y = true;
  Result<RgbImage> r = RenderPlot({a, b}, options);
  REQUIRE(r.ok());
  CHECK(r.value().width() == 800);
  CHECK(r.value().height() == 500);
  CHECK(CountColour(r.value(), Rgb{200, 0, 0}) > 100);      // the passive line
  CHECK(CountColour(r.value(), Rgb{31, 119, 180}) > 100);   // the active line, palette colour 0
  CHECK(CountColour(r.value(), Rgb{199, 221, 237}) > 500);  // its band, a light tint
  const std::string path = dir.File("plot.png");
  REQUIRE(WritePlotPng(path, {a, b}, options).ok());
  CHECK(ReadBytes(path).compare(0, 8, "\x89PNG\r\n\x1a\n") == 0);
  if (const char* out = std::getenv("AMLOC_IO_TEST_OUT")) {
    WritePng(std::string(out) + "/plot_log.png", r.value());
    options.log_x = options.log_y = false;
    WritePng(std::string(out) + "/plot_lin.png", RenderPlot({a, b}, options).value());
  }
}

TEST_CASE("line plot refuses empty or inconsistent series") {
  CHECK_FALSE(RenderPlot({}, {}).ok());
  CHECK_FALSE(RenderPlot({PlotSeries{"x", {1, 2}, {1}, {}, {}}}, {}).ok());
  PlotOptions log;
  log.log_y = true;
  CHECK_FALSE(RenderPlot({PlotSeries{"x", {1, 2}, {0, -1}, {}, {}}}, log).ok());
  PlotOptions tiny;
  tiny.width = 30;
  tiny.height = 30;
  CHECK_FALSE(RenderPlot({PlotSeries{"x", {1, 2}, {1, 2}, {}, {}}}, tiny).ok());
  // A single point still gets a valid range.
  CHECK(RenderPlot({PlotSeries{"x", {3}, {3}, {}, {}}}, {}).ok());
}

}  // namespace
}  // namespace amloc
