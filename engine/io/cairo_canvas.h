// A canvas to draw figures on, with text in DejaVu Sans (the packaged font,
// fonts-dejavu-core): it keeps what is drawn as a list of cairo operations, so
// the finished Figure replays them onto any target, pixels or vectors
// (figure.h). Text is measured on a private context with the figure's font
// options, so the layout is the same on every target.
#ifndef AMLOC_ENGINE_IO_CAIRO_CANVAS_H_
#define AMLOC_ENGINE_IO_CAIRO_CANVAS_H_

#include <cairo.h>

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "engine/io/figure.h"
#include "engine/io/png_image.h"

namespace amloc {

class CairoCanvas {
 public:
  // A white canvas of `width` × `height` pixels.
  CairoCanvas(int width, int height);
  ~CairoCanvas();
  CairoCanvas(const CairoCanvas&) = delete;
  CairoCanvas& operator=(const CairoCanvas&) = delete;

  // Appends `op`, plain cairo calls, to the drawing. It runs each time the figure
  // is drawn, on a context whose state the operations before it left, so it
  // captures what it draws by value.
  void Draw(std::function<void(cairo_t*)> op);
  // Sets the source colour.
  void SetColor(Rgb c, double alpha = 1.0);
  // Returns the advance width of `text` at `size` pixels.
  double TextWidth(const std::string& text, double size, bool bold = false);
  // Draws `text` with its baseline at y; `align` 0 puts its left end at x, 0.5
  // its centre, 1 its right end.
  void Text(double x, double y, const std::string& text, double size, double align = 0,
            bool bold = false);
  // Draws `text` turned 90° counter-clockwise, centred on (x, y), reading upwards.
  void TextUp(double x, double y, const std::string& text, double size);
  // Draws `cells`, each pixel a `scale` × `scale` square with sharp edges, with
  // the top-left corner at (x, y): one raster image, also in vector formats.
  void DrawCells(const RgbImage& cells, double x, double y, int scale);
  // Returns what was drawn so far as a figure.
  Figure ToFigure() const;

 private:
  std::vector<std::function<void(cairo_t*)>> ops_;
  cairo_surface_t* measure_surface_;
  cairo_t* measure_;
  int width_, height_;
};

// Sets the font options figures are measured and drawn with whatever the target
// (vector surfaces default to other ones): hinted metrics, so text is as wide in
// a PDF or SVG as it was measured and as it is in a PNG.
void SetFigureFontOptions(cairo_t* cr);

// Returns "10" with `exponent` in superscript digits ("10⁻³").
std::string PowerOfTen(int exponent);

}  // namespace amloc

#endif  // AMLOC_ENGINE_IO_CAIRO_CANVAS_H_
