#include "engine/io/figure.h"

#include <cairo-pdf.h>
#include <cairo-svg.h>

#include <algorithm>
#include <cstdint>
#include <utility>

#include "engine/io/atomic_file.h"
#include "engine/io/cairo_canvas.h"
#include "engine/io/svg_tidy.h"

namespace amloc {
namespace {

// cairo's stream callback: appends to the std::string in `closure`.
cairo_status_t AppendToString(void* closure, const unsigned char* data, unsigned int length) {
  static_cast<std::string*>(closure)->append(reinterpret_cast<const char*>(data), length);
  return CAIRO_STATUS_SUCCESS;
}

// Returns a vector surface of `format` writing to `document`.
cairo_surface_t* VectorSurface(FigureFormat format, std::string* document, int width, int height) {
  if (format == FigureFormat::kPdf) {
    cairo_surface_t* pdf =
        cairo_pdf_surface_create_for_stream(AppendToString, document, width, height);
    // No creation date: the same figure gives the same bytes, as merge promises.
    cairo_pdf_surface_set_metadata(pdf, CAIRO_PDF_METADATA_CREATE_DATE, "");
    cairo_pdf_surface_set_metadata(pdf, CAIRO_PDF_METADATA_CREATOR, "amloc");
    return pdf;
  }
  cairo_surface_t* svg =
      cairo_svg_surface_create_for_stream(AppendToString, document, width, height);
  cairo_svg_surface_set_document_unit(svg, CAIRO_SVG_UNIT_PT);
  return svg;
}

}  // namespace

std::string FigureFileName(const std::string& stem, FigureFormat format) {
  return stem + "." + NameOf(format, kFigureFormatNames);
}

Figure::Figure(std::function<void(cairo_t*)> draw, int width, int height)
    : draw_(std::make_shared<const std::function<void(cairo_t*)>>(std::move(draw))),
      width_(width),
      height_(height) {}

void Figure::DrawOnto(cairo_t* cr, double x, double y) const {
  cairo_save(cr);
  cairo_translate(cr, x, y);
  cairo_rectangle(cr, 0, 0, width_, height_);
  cairo_clip(cr);
  SetFigureFontOptions(cr);
  (*draw_)(cr);
  cairo_restore(cr);
}

RgbImage Figure::Rasterize() const {
  cairo_surface_t* surface = cairo_image_surface_create(CAIRO_FORMAT_RGB24, width_, height_);
  cairo_t* cr = cairo_create(surface);
  cairo_set_source_rgb(cr, 1, 1, 1);
  cairo_paint(cr);
  DrawOnto(cr, 0, 0);
  cairo_destroy(cr);
  cairo_surface_flush(surface);
  const int stride = cairo_image_surface_get_stride(surface);
  const unsigned char* data = cairo_image_surface_get_data(surface);
  RgbImage image(width_, height_);
  for (int y = 0; y < height_; ++y) {
    // RGB24 pixels are native-endian 32-bit words 0x00RRGGBB.
    const auto* row = reinterpret_cast<const std::uint32_t*>(data + static_cast<long>(y) * stride);
    for (int x = 0; x < width_; ++x) {
      const std::uint32_t p = row[x];
      image.SetPixel(x, y,
                     Rgb{static_cast<std::uint8_t>(p >> 16), static_cast<std::uint8_t>(p >> 8),
                         static_cast<std::uint8_t>(p)});
    }
  }
  cairo_surface_destroy(surface);
  return image;
}

Status Figure::Write(const std::string& path, FigureFormat format) const {
  if (format == FigureFormat::kPng) return WritePng(path, Rasterize());
  std::string document;
  cairo_surface_t* surface = VectorSurface(format, &document, width_, height_);
  cairo_t* cr = cairo_create(surface);
  DrawOnto(cr, 0, 0);
  cairo_show_page(cr);
  cairo_destroy(cr);
  cairo_surface_finish(surface);
  const cairo_status_t status = cairo_surface_status(surface);
  cairo_surface_destroy(surface);
  if (status != CAIRO_STATUS_SUCCESS)
    return MakeError(path, 0, "", std::string("cairo: ") + cairo_status_to_string(status));
  return WriteTextFileAtomically(path, format == FigureFormat::kSvg ? TidySvg(document) : document);
}

Figure ComposeStrip(const std::vector<Figure>& figures, int per_row) {
  constexpr int kGap = 12;
  per_row = std::max(1, per_row);
  int cell_w = 0, cell_h = 0;
  for (const Figure& figure : figures) {
    cell_w = std::max(cell_w, figure.width());
    cell_h = std::max(cell_h, figure.height());
  }
  const int count = static_cast<int>(figures.size());
  const int columns = std::min(count, per_row), rows = (count + per_row - 1) / per_row;
  CairoCanvas strip(columns * cell_w + (columns + 1) * kGap, rows * cell_h + (rows + 1) * kGap);
  for (int i = 0; i < count; ++i) {
    const double x = kGap + (i % per_row) * (cell_w + kGap),
                 y = kGap + (i / per_row) * (cell_h + kGap);
    strip.Draw([figure = figures[i], x, y](cairo_t* cr) { figure.DrawOnto(cr, x, y); });
  }
  return strip.ToFigure();
}

}  // namespace amloc
