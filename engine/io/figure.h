// A finished figure, kept as a function that draws it rather than as pixels: it
// is replayed onto an image for PNG and for tests, and onto a PDF or SVG surface
// as vectors, so plots go into LaTeX sharp at any size. Raster content (a map's
// cells) stays raster, one image per figure. (No cairo recording surface is kept:
// Debian 12's cairo 1.16 SVG backend leaks recordings it is given as sources.)
#ifndef AMLOC_ENGINE_IO_FIGURE_H_
#define AMLOC_ENGINE_IO_FIGURE_H_

#include <cairo.h>

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "engine/common/enum_names.h"
#include "engine/common/status.h"
#include "engine/io/png_image.h"

namespace amloc {

// The file format figures are written in (--figure-format).
enum class FigureFormat { kPng, kPdf, kSvg };

inline constexpr EnumName<FigureFormat> kFigureFormatNames[] = {
    {FigureFormat::kPng, "png"},
    {FigureFormat::kPdf, "pdf"},
    {FigureFormat::kSvg, "svg"},
};

// Returns `stem` with the format's extension: FigureFileName("entropy", kPdf) = "entropy.pdf".
std::string FigureFileName(const std::string& stem, FigureFormat format);

class Figure {
 public:
  // A figure of `width` × `height` pixels that `draw` draws onto a context with
  // its top-left corner at the origin; `draw` may run any number of times.
  Figure(std::function<void(cairo_t*)> draw, int width, int height);

  int width() const { return width_; }
  int height() const { return height_; }
  // Returns the figure's pixels (one pixel per unit).
  RgbImage Rasterize() const;
  // Writes the figure to `path` in `format`, atomically; PDF and SVG measure one
  // point per pixel. Errors name the file.
  Status Write(const std::string& path, FigureFormat format) const;
  // Draws the figure onto `cr` with its top-left corner at (x, y), clipped to
  // its own extents.
  void DrawOnto(cairo_t* cr, double x, double y) const;

 private:
  std::shared_ptr<const std::function<void(cairo_t*)>> draw_;
  int width_ = 0, height_ = 0;
};

// Returns `figures` side by side, at most `per_row` to a row, 12 white pixels
// apart (each in a cell as large as the largest); the paper's Fig. 14 strip.
Figure ComposeStrip(const std::vector<Figure>& figures, int per_row = 4);

}  // namespace amloc

#endif  // AMLOC_ENGINE_IO_FIGURE_H_
