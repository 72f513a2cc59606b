#include "engine/io/cairo_canvas.h"

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <utility>

namespace amloc {
namespace {

// Selects DejaVu Sans at `size` pixels on `cr`.
void SelectFont(cairo_t* cr, double size, bool bold) {
  cairo_select_font_face(cr, "DejaVu Sans", CAIRO_FONT_SLANT_NORMAL,
                         bold ? CAIRO_FONT_WEIGHT_BOLD : CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size(cr, size);
}

}  // namespace

void SetFigureFontOptions(cairo_t* cr) {
  cairo_font_options_t* options = cairo_font_options_create();
  cairo_font_options_set_hint_metrics(options, CAIRO_HINT_METRICS_ON);
  cairo_set_font_options(cr, options);
  cairo_font_options_destroy(options);
}

CairoCanvas::CairoCanvas(int width, int height)
    : measure_surface_(cairo_image_surface_create(CAIRO_FORMAT_RGB24, 1, 1)),
      measure_(cairo_create(measure_surface_)),
      width_(std::max(1, width)),
      height_(std::max(1, height)) {
  SetFigureFontOptions(measure_);
  Draw([](cairo_t* cr) {
    cairo_set_source_rgb(cr, 1, 1, 1);
    cairo_paint(cr);
  });
}

CairoCanvas::~CairoCanvas() {
  cairo_destroy(measure_);
  cairo_surface_destroy(measure_surface_);
}

void CairoCanvas::Draw(std::function<void(cairo_t*)> op) { ops_.push_back(std::move(op)); }

void CairoCanvas::SetColor(Rgb c, double alpha) {
  Draw([c, alpha](cairo_t* cr) {
    cairo_set_source_rgba(cr, c.r / 255.0, c.g / 255.0, c.b / 255.0, alpha);
  });
}

double CairoCanvas::TextWidth(const std::string& text, double size, bool bold) {
  SelectFont(measure_, size, bold);
  cairo_text_extents_t extents;
  cairo_text_extents(measure_, text.c_str(), &extents);
  return extents.x_advance;
}

void CairoCanvas::Text(double x, double y, const std::string& text, double size, double align,
                       bool bold) {
  const double left = x - align * TextWidth(text, size, bold);
  Draw([left, y, text, size, bold](cairo_t* cr) {
    SelectFont(cr, size, bold);
    cairo_move_to(cr, left, y);
    cairo_show_text(cr, text.c_str());
  });
}

void CairoCanvas::TextUp(double x, double y, const std::string& text, double size) {
  Draw([x, y](cairo_t* cr) {
    cairo_save(cr);
    cairo_translate(cr, x, y);
    cairo_rotate(cr, -1.5707963267948966);
  });
  Text(0, 0, text, size, 0.5);
  Draw(cairo_restore);
}

void CairoCanvas::DrawCells(const RgbImage& cells, double x, double y, int scale) {
  const int w = cells.width(), h = cells.height();
  if (w <= 0 || h <= 0) return;
  // RGB24 pixels are native-endian 32-bit words 0x00RRGGBB.
  auto pixels = std::make_shared<std::vector<std::uint32_t>>(static_cast<std::size_t>(w) * h);
  for (int row = 0; row < h; ++row) {
    for (int col = 0; col < w; ++col) {
      const Rgb c = cells.Get(col, row);
      (*pixels)[static_cast<std::size_t>(row) * w + col] =
          (static_cast<std::uint32_t>(c.r) << 16) | (static_cast<std::uint32_t>(c.g) << 8) | c.b;
    }
  }
  // A fresh image on each target: no cairo surface outlives the document drawn.
  Draw([pixels, w, h, x, y, scale](cairo_t* cr) {
    cairo_surface_t* image = cairo_image_surface_create(CAIRO_FORMAT_RGB24, w, h);
    cairo_surface_flush(image);
    const int stride = cairo_image_surface_get_stride(image);
    unsigned char* data = cairo_image_surface_get_data(image);
    for (int row = 0; row < h; ++row) {
      std::memcpy(data + static_cast<long>(row) * stride,
                  pixels->data() + static_cast<std::size_t>(row) * w, sizeof(std::uint32_t) * w);
    }
    cairo_surface_mark_dirty(image);
    cairo_save(cr);
    cairo_translate(cr, x, y);
    cairo_scale(cr, scale, scale);
    cairo_set_source_surface(cr, image, 0, 0);
    cairo_pattern_set_filter(cairo_get_source(cr), CAIRO_FILTER_NEAREST);
    cairo_paint(cr);
    cairo_restore(cr);
    cairo_surface_destroy(image);
  });
}

Figure CairoCanvas::ToFigure() const {
  auto ops = std::make_shared<const std::vector<std::function<void(cairo_t*)>>>(ops_);
  return Figure(
      [ops](cairo_t* cr) {
        for (const auto& op : *ops) op(cr);
      },
      width_, height_);
}

std::string PowerOfTen(int exponent) {
  static const char* const kSuperscript[] = {"⁰", "¹", "²", "³", "⁴", "⁵", "⁶", "⁷", "⁸", "⁹"};
  std::string label = exponent < 0 ? "10⁻" : "10";
  for (char digit : std::to_string(exponent < 0 ? -exponent : exponent))
    label += kSuperscript[digit - '0'];
  return label;
}

}  // namespace amloc
