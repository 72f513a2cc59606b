// A canvas to draw figures on, with text in DejaVu Sans (the packaged font,
// fonts-dejavu-core): a cairo recording surface, so the finished Figure can be
// rasterised or written as vectors (figure.h).
#ifndef AMLOC_ENGINE_IO_CAIRO_CANVAS_H_
#define AMLOC_ENGINE_IO_CAIRO_CANVAS_H_

#include <cairo.h>

#include <string>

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

  cairo_t* cr() { return cr_; }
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
  // the top-left corner at (x, y).
  void DrawCells(const RgbImage& cells, double x, double y, int scale);
  // Returns what was drawn so far as a figure (the canvas draws on into it).
  Figure ToFigure();

 private:
  // Selects the font at `size` pixels.
  void Font(double size, bool bold);

  cairo_surface_t* surface_;
  cairo_t* cr_;
  int width_, height_;
};

// Returns "10" with `exponent` in superscript digits ("10⁻³").
std::string PowerOfTen(int exponent);

}  // namespace amloc

#endif  // AMLOC_ENGINE_IO_CAIRO_CANVAS_H_
