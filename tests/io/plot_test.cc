#include "engine/io/plot.h"

#include <catch2/catch.hpp>
#include <cmath>
#include <cstdlib>
#include <string>
#include <vector>

#include "engine/io/cairo_canvas.h"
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

TEST_CASE("text is set in DejaVu Sans as typed, upper and lower case") {
  CairoCanvas canvas(200, 50);
  const double lower = canvas.TextWidth("ms per update", 13);
  CHECK(lower > 40);  // a real font was found: ~7 px per letter
  CHECK(lower != Approx(canvas.TextWidth("MS PER UPDATE", 13)));
  CHECK(canvas.TextWidth("ms", 26) == Approx(2 * canvas.TextWidth("ms", 13)).epsilon(0.05));
  canvas.SetColor(kBlack);
  canvas.Text(10, 30, "amloc", 20);
  const RgbImage image = canvas.ToFigure().Rasterize();
  CHECK(CountColour(image, kBlack) > 20);
  CHECK(image.Get(150, 10) == kWhite);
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
  Result<Figure> figure = RenderPlot({a, b}, options);
  REQUIRE(figure.ok());
  const RgbImage image = figure.value().Rasterize();
  CHECK(image.width() == 800);
  CHECK(image.height() == 500);
  CHECK(CountColour(image, Rgb{200, 0, 0}) > 100);      // the passive line
  CHECK(CountColour(image, Rgb{31, 119, 180}) > 100);   // the active line, palette colour 0
  CHECK(CountColour(image, Rgb{199, 221, 236}) > 500);  // its band, a light tint
  const std::string path = dir.File("plot.png");
  REQUIRE(WritePlot(path, {a, b}, options, FigureFormat::kPng).ok());
  CHECK(ReadBytes(path).compare(0, 8, "\x89PNG\r\n\x1a\n") == 0);
  if (const char* out = std::getenv("AMLOC_IO_TEST_OUT")) {
    WritePng(std::string(out) + "/plot_log.png", image);
    options.log_x = options.log_y = false;
    WritePng(std::string(out) + "/plot_lin.png", RenderPlot({a, b}, options).value().Rasterize());
  }
}

TEST_CASE("the legend stands beside the plot, not over the data") {
  // A line across the whole plot: a legend inside the frame would cover part of it.
  PlotSeries flat{"flat", {0, 1, 2, 3, 4}, {1, 1, 1, 1, 1}, {0.5, 0.5, 0.5, 0.5, 0.5}, {}};
  PlotOptions options;
  options.band_note = "shaded: ± 1 std";
  const RgbImage image = RenderPlot({flat}, options).value().Rasterize();
  // The frame's right edge: the rightmost column that is black over half the image's height.
  int frame_right = -1;
  for (int x = image.width() - 1; x >= 0 && frame_right < 0; --x) {
    int black = 0;
    for (int y = 0; y < image.height(); ++y) black += image.Get(x, y) == kBlack;
    if (black > image.height() / 2) frame_right = x;
  }
  REQUIRE(frame_right > image.width() / 2);
  REQUIRE(frame_right < image.width() - 60);
  int line_right = 0, line_inside = 0;
  const Rgb line{31, 119, 180};
  for (int y = 0; y < image.height(); ++y) {
    for (int x = 0; x < image.width(); ++x) {
      if (image.Get(x, y) != line) continue;
      (x > frame_right ? line_right : line_inside) += 1;
    }
  }
  CHECK(line_right > 10);    // the legend's swatch, beside the frame
  CHECK(line_inside > 500);  // the data line, whole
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
