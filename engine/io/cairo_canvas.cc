#include "engine/io/cairo_canvas.h"

#include <algorithm>
#include <cstdint>

namespace amloc {

CairoCanvas::CairoCanvas(int width, int height)
    : width_(std::max(1, width)), height_(std::max(1, height)) {
  const cairo_rectangle_t extents{0, 0, static_cast<double>(width_), static_cast<double>(height_)};
  surface_ = cairo_recording_surface_create(CAIRO_CONTENT_COLOR, &extents);
  cr_ = cairo_create(surface_);
  cairo_set_source_rgb(cr_, 1, 1, 1);
  cairo_paint(cr_);
}

CairoCanvas::~CairoCanvas() {
  cairo_destroy(cr_);
  cairo_surface_destroy(surface_);
}

void CairoCanvas::SetColor(Rgb c, double alpha) {
  cairo_set_source_rgba(cr_, c.r / 255.0, c.g / 255.0, c.b / 255.0, alpha);
}

void CairoCanvas::Font(double size, bool bold) {
  cairo_select_font_face(cr_, "DejaVu Sans", CAIRO_FONT_SLANT_NORMAL,
                         bold ? CAIRO_FONT_WEIGHT_BOLD : CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size(cr_, size);
}

double CairoCanvas::TextWidth(const std::string& text, double size, bool bold) {
  Font(size, bold);
  cairo_text_extents_t extents;
  cairo_text_extents(cr_, text.c_str(), &extents);
  return extents.x_advance;
}

void CairoCanvas::Text(double x, double y, const std::string& text, double size, double align,
                       bool bold) {
  const double width = TextWidth(text, size, bold);
  cairo_move_to(cr_, x - align * width, y);
  cairo_show_text(cr_, text.c_str());
}

void CairoCanvas::TextUp(double x, double y, const std::string& text, double size) {
  cairo_save(cr_);
  cairo_translate(cr_, x, y);
  cairo_rotate(cr_, -1.5707963267948966);
  Text(0, 0, text, size, 0.5);
  cairo_restore(cr_);
}

void CairoCanvas::DrawCells(const RgbImage& cells, double x, double y, int scale) {
  if (cells.width() <= 0 || cells.height() <= 0) return;
  cairo_surface_t* image =
      cairo_image_surface_create(CAIRO_FORMAT_RGB24, cells.width(), cells.height());
  cairo_surface_flush(image);
  const int stride = cairo_image_surface_get_stride(image);
  unsigned char* data = cairo_image_surface_get_data(image);
  for (int row = 0; row < cells.height(); ++row) {
    // RGB24 pixels are native-endian 32-bit words 0x00RRGGBB.
    auto* out = reinterpret_cast<std::uint32_t*>(data + static_cast<long>(row) * stride);
    for (int col = 0; col < cells.width(); ++col) {
      const Rgb c = cells.Get(col, row);
      out[col] =
          (static_cast<std::uint32_t>(c.r) << 16) | (static_cast<std::uint32_t>(c.g) << 8) | c.b;
    }
  }
  cairo_surface_mark_dirty(image);
  cairo_save(cr_);
  cairo_translate(cr_, x, y);
  cairo_scale(cr_, scale, scale);
  cairo_set_source_surface(cr_, image, 0, 0);
  cairo_pattern_set_filter(cairo_get_source(cr_), CAIRO_FILTER_NEAREST);
  cairo_paint(cr_);
  cairo_restore(cr_);
  cairo_surface_destroy(image);
}

Figure CairoCanvas::ToFigure() {
  cairo_surface_flush(surface_);
  return Figure(cairo_surface_reference(surface_), width_, height_);
}

std::string PowerOfTen(int exponent) {
  static const char* const kSuperscript[] = {"⁰", "¹", "²", "³", "⁴", "⁵", "⁶", "⁷", "⁸", "⁹"};
  std::string label = exponent < 0 ? "10⁻" : "10";
  for (char digit : std::to_string(exponent < 0 ? -exponent : exponent))
    label += kSuperscript[digit - '0'];
  return label;
}

}  // namespace amloc
