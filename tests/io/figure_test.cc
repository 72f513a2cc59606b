#include "engine/io/figure.h"

#include <catch2/catch.hpp>
#include <string>
#include <vector>

#include "engine/io/belief_picture.h"
#include "engine/io/cairo_canvas.h"
#include "engine/io/plot.h"
#include "engine/io/svg_tidy.h"
#include "tests/support/files.h"
#include "tests/support/temp_dir.h"

namespace amloc {
namespace {

using test::ReadBytes;
using test::TempDir;

// Returns how often `needle` occurs in `text`.
int Occurrences(const std::string& text, const std::string& needle) {
  int n = 0;
  for (std::size_t at = text.find(needle); at != std::string::npos;
       at = text.find(needle, at + needle.size()))
    ++n;
  return n;
}

Figure SmallPlot() {
  PlotSeries series{"curve", {1, 2, 3, 4}, {4, 3, 1, 2}, {0.5, 0.5, 0.5, 0.5}, {}};
  PlotOptions options;
  options.title = "a plot";
  options.x_label = "readings";
  options.y_label = "entropy (nats)";
  options.band_note = "shaded: ± 1 std";
  return RenderPlot({series}, options).value();
}

Figure SmallBeliefPicture() {
  GridMap map;
  map.geometry = GridGeometry::Create(0, 0, 0.1, 12, 8, 4).value();
  map.free = AlignedBuffer<std::uint8_t>(map.geometry.slice_stride());
  for (int iy = 1; iy < 7; ++iy) {
    for (int ix = 1; ix < 11; ++ix) map.free[iy * map.geometry.row_stride() + ix] = 1;
  }
  map.free_cells = 60;
  Belief belief(map.geometry);
  belief.At(1, 3, 4) = 1.0f;
  BeliefPictureOptions options;
  options.scale = 10;
  options.caption = "update 1";
  options.truth = Pose2{0.45, 0.35, 0};
  return RenderBeliefPicture(belief, map, options).value();
}

TEST_CASE("figure file names carry the format's extension") {
  CHECK(FigureFileName("out/entropy", FigureFormat::kPng) == "out/entropy.png");
  CHECK(FigureFileName("out/entropy", FigureFormat::kPdf) == "out/entropy.pdf");
  CHECK(FigureFileName("out/entropy", FigureFormat::kSvg) == "out/entropy.svg");
  CHECK(ParseName("svg", kFigureFormatNames, "figure_format").value() == FigureFormat::kSvg);
  CHECK_FALSE(ParseName("eps", kFigureFormatNames, "figure_format").ok());
}

TEST_CASE("a plot is written as vectors to PDF and SVG, with no raster in them") {
  TempDir dir;
  const Figure plot = SmallPlot();
  REQUIRE(plot.Write(dir.File("plot.pdf"), FigureFormat::kPdf).ok());
  REQUIRE(plot.Write(dir.File("plot.svg"), FigureFormat::kSvg).ok());
  const std::string pdf = ReadBytes(dir.File("plot.pdf"));
  CHECK(pdf.compare(0, 5, "%PDF-") == 0);
  CHECK(pdf.find("/MediaBox [ 0 0 800 500 ]") != std::string::npos);  // one point per pixel
  CHECK(Occurrences(pdf, "/Subtype /Image") == 0);
  CHECK(pdf.find("DejaVu") != std::string::npos);  // the text is text, in an embedded font
  const std::string svg = ReadBytes(dir.File("plot.svg"));
  CHECK(svg.compare(0, 5, "<?xml") == 0);
  CHECK(Occurrences(svg, "<svg ") == 1);
  CHECK(svg.find("width=\"800pt\" height=\"500pt\" viewBox=\"0 0 800 500\"") !=
        std::string::npos);  // one point per pixel
  CHECK(svg.compare(svg.find_last_not_of("\n") - 5, 6, "</svg>") == 0);
  CHECK(Occurrences(svg, "<image") == 0);
  CHECK(Occurrences(svg, "<path") > 10);
  // The text is glyph outlines defined once and placed where each letter stands.
  CHECK(Occurrences(svg, "<symbol") > 10);
  CHECK(Occurrences(svg, "<use xlink:href=\"#glyph") > 40);
}

TEST_CASE("the same figure gives the same bytes: no creation date in the PDF") {
  TempDir dir;
  for (FigureFormat format : {FigureFormat::kPdf, FigureFormat::kSvg}) {
    const std::string a = dir.File(FigureFileName("a", format));
    const std::string b = dir.File(FigureFileName("b", format));
    REQUIRE(SmallPlot().Write(a, format).ok());
    REQUIRE(SmallPlot().Write(b, format).ok());
    CHECK(ReadBytes(a).find("/CreationDate") == std::string::npos);
    CHECK(ReadBytes(a) == ReadBytes(b));
    const Figure picture = SmallBeliefPicture();
    REQUIRE(picture.Write(a, format).ok());
    REQUIRE(picture.Write(b, format).ok());
    CHECK(ReadBytes(a) == ReadBytes(b));
  }
}

TEST_CASE("a belief picture keeps its cells as one raster among the vectors") {
  TempDir dir;
  const Figure picture = SmallBeliefPicture();
  REQUIRE(picture.Write(dir.File("belief.pdf"), FigureFormat::kPdf).ok());
  REQUIRE(picture.Write(dir.File("belief.svg"), FigureFormat::kSvg).ok());
  const std::string pdf = ReadBytes(dir.File("belief.pdf"));
  // The cells, 12 × 8 pixels, drawn unsmoothed at 10 points a cell.
  CHECK(Occurrences(pdf, "/Subtype /Image") == 1);
  CHECK(pdf.find("/Width 12") != std::string::npos);
  CHECK(pdf.find("/Height 8") != std::string::npos);
  CHECK(pdf.find("/Interpolate true") == std::string::npos);
  const std::string svg = ReadBytes(dir.File("belief.svg"));
  REQUIRE(Occurrences(svg, "<image") == 1);
  const std::string image = svg.substr(svg.find("<image"), 200);
  CHECK(image.find("width=\"12\" height=\"8\"") != std::string::npos);
  CHECK(image.find("image-rendering:optimizeSpeed;image-rendering:pixelated") != std::string::npos);
}

TEST_CASE("SVG ids are numbered in each document, whatever the process drew before") {
  const std::string svg =
      "<image id=\"image17\" xlink:href=\"data:image/png;base64,image9\"/>"
      "<g id=\"surface12\"><use xlink:href=\"#image17\"/><use xlink:href=\"#glyph0-1\"/>"
      "<g clip-path=\"url(#clip3)\"/><use xlink:href=\"#image4\"/></g>";
  CHECK(TidySvg(svg) ==
        "<image style=\"image-rendering:optimizeSpeed;image-rendering:pixelated\" "
        "id=\"image1\" xlink:href=\"data:image/png;base64,image9\"/>"
        "<g id=\"surface1\"><use xlink:href=\"#image1\"/><use xlink:href=\"#glyph0-1\"/>"
        "<g clip-path=\"url(#clip3)\"/><use xlink:href=\"#image2\"/></g>");
}

TEST_CASE("PNG is the figure rasterised, and a failed write names the file") {
  TempDir dir;
  const Figure picture = SmallBeliefPicture();
  const RgbImage pixels = picture.Rasterize();
  CHECK(pixels.width() == picture.width());
  CHECK(pixels.height() == picture.height());
  REQUIRE(picture.Write(dir.File("belief.png"), FigureFormat::kPng).ok());
  CHECK(ReadBytes(dir.File("belief.png")).compare(0, 8, "\x89PNG\r\n\x1a\n") == 0);
  for (FigureFormat format : {FigureFormat::kPng, FigureFormat::kPdf, FigureFormat::kSvg}) {
    const std::string path =
        dir.File("missing/belief." + std::string(NameOf(format, kFigureFormatNames)));
    const Status written = picture.Write(path, format);
    REQUIRE_FALSE(written.ok());
    CHECK(written.error().file == path);
  }
}

TEST_CASE("a strip sets its figures side by side, 12 pixels apart, pixel for pixel") {
  const Figure a = SmallBeliefPicture(), b = SmallPlot();
  const Figure strip = ComposeStrip({a, b, a}, 2);
  const int cell_w = std::max(a.width(), b.width()), cell_h = std::max(a.height(), b.height());
  REQUIRE(strip.width() == 2 * cell_w + 3 * 12);
  REQUIRE(strip.height() == 2 * cell_h + 3 * 12);
  const RgbImage pixels = strip.Rasterize(), first = a.Rasterize(), second = b.Rasterize();
  int differing = 0;
  for (int y = 0; y < first.height(); ++y) {
    for (int x = 0; x < first.width(); ++x) {
      differing += pixels.Get(12 + x, 12 + y) != first.Get(x, y);           // row 1, left
      differing += pixels.Get(12 + x, 24 + cell_h + y) != first.Get(x, y);  // row 2, left
    }
  }
  for (int y = 0; y < second.height(); ++y) {
    for (int x = 0; x < second.width(); ++x)
      differing += pixels.Get(24 + cell_w + x, 12 + y) != second.Get(x, y);  // row 1, right
  }
  CHECK(differing == 0);
  CHECK(pixels.Get(6, 6) == kWhite);  // the gap
}

}  // namespace
}  // namespace amloc
