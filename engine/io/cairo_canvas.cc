#include "engine/io/cairo_canvas.h"

#include <algorithm>
#include <cstdint>

namespace amloc {

CairoCanvas::CairoCanvas(int width, int height)
    : surface_(
          cairo_image_surface_create(CAIRO_FORMAT_RGB24, std::max(1, width), std::max(1, height))),
      cr_(cairo_create(surface_)) {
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

void CairoCanvas::Blit(const RgbImage& image, int x, int y) {
  cairo_surface_flush(surface_);
  const int width = cairo_image_surface_get_width(surface_);
  const int height = cairo_image_surface_get_height(surface_);
  const int stride = cairo_image_surface_get_stride(surface_);
  unsigned char* data = cairo_image_surface_get_data(surface_);
  for (int row = 0; row < image.height(); ++row) {
    if (y + row < 0 || y + row >= height) continue;
    auto* out = reinterpret_cast<std::uint32_t*>(data + static_cast<long>(y + row) * stride);
    for (int col = 0; col < image.width(); ++col) {
      if (x + col < 0 || x + col >= width) continue;
      const Rgb c = image.Get(col, row);
      out[x + col] =
          (static_cast<std::uint32_t>(c.r) << 16) | (static_cast<std::uint32_t>(c.g) << 8) | c.b;
    }
  }
  cairo_surface_mark_dirty(surface_);
}

RgbImage CairoCanvas::ToImage() {
  cairo_surface_flush(surface_);
  const int width = cairo_image_surface_get_width(surface_);
  const int height = cairo_image_surface_get_height(surface_);
  const int stride = cairo_image_surface_get_stride(surface_);
  const unsigned char* data = cairo_image_surface_get_data(surface_);
  RgbImage image(width, height);
  for (int y = 0; y < height; ++y) {
    // RGB24 pixels are native-endian 32-bit words 0x00RRGGBB.
    const auto* row = reinterpret_cast<const std::uint32_t*>(data + static_cast<long>(y) * stride);
    for (int x = 0; x < width; ++x) {
      const std::uint32_t p = row[x];
      image.SetPixel(x, y,
                     Rgb{static_cast<std::uint8_t>(p >> 16), static_cast<std::uint8_t>(p >> 8),
                         static_cast<std::uint8_t>(p)});
    }
  }
  return image;
}

std::string PowerOfTen(int exponent) {
  static const char* const kSuperscript[] = {"⁰", "¹", "²", "³", "⁴", "⁵", "⁶", "⁷", "⁸", "⁹"};
  std::string label = exponent < 0 ? "10⁻" : "10";
  for (char digit : std::to_string(exponent < 0 ? -exponent : exponent))
    label += kSuperscript[digit - '0'];
  return label;
}

}  // namespace amloc
