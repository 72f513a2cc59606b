#include "engine/io/map_figure.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "engine/io/colormap.h"

namespace amloc {
namespace {

constexpr double kFullTurn = 6.283185307179586;
constexpr double kTick = 12, kLabel = 13, kPad = 6, kTickLen = 5, kBarWidth = 16;

// Returns a round length near `approx`: 1, 2 or 5 × 10^k.
double NiceStep(double approx) {
  const double mag = std::pow(10.0, std::floor(std::log10(approx)));
  const double f = approx / mag;
  return (f < 1.5 ? 1 : f < 3.5 ? 2 : f < 7.5 ? 5 : 10) * mag;
}

std::string Metres(double v) {
  char text[32];
  std::snprintf(text, sizeof(text), "%g", std::fabs(v) < 1e-9 ? 0.0 : v);
  return text;
}

// The axes' frame: the world's when the grid is not rotated in it, else the grid's.
bool WorldAxes(const GridMap& map) { return map.map_to_world.theta == 0; }

}  // namespace

void StrokePose(CairoCanvas& canvas, double cx, double cy, double radius, double heading, Rgb c) {
  canvas.SetColor(c);
  canvas.Draw([cx, cy, radius, heading](cairo_t* cr) {
    cairo_set_line_width(cr, std::max(3.0, radius / 4));
    cairo_new_sub_path(cr);
    cairo_arc(cr, cx, cy, radius, 0, kFullTurn);
    cairo_stroke(cr);
    cairo_move_to(cr, cx, cy);  // image y points down, so the heading's sin flips
    cairo_line_to(cr, cx + 2 * radius * std::cos(heading), cy - 2 * radius * std::sin(heading));
    cairo_stroke(cr);
  });
}

MapFigure::MapFigure(const GridMap& map, int scale, const RgbImage& cells,
                     const std::string& caption, const std::string& colorbar_label)
    : map_(map), colorbar_label_(colorbar_label) {
  const GridGeometry& g = map.geometry;
  const bool world = WorldAxes(map);
  const double y0 = g.origin_y() + (world ? map.map_to_world.y : 0);
  const double step = NiceStep(std::max(g.nx(), g.ny()) * g.xy_res() / 6);
  CairoCanvas measure(1, 1);
  double tick_w = 0;
  for (double v = std::ceil(y0 / step) * step; v <= y0 + g.ny() * g.xy_res() + 1e-9; v += step)
    tick_w = std::max(tick_w, measure.TextWidth(Metres(v), kTick));
  layout_.scale = scale;
  layout_.ny = g.ny();
  layout_.left = static_cast<int>(std::ceil(kPad + kLabel + kPad + tick_w + kTickLen));
  layout_.top = static_cast<int>(kLabel + 3 * kPad);  // the caption and the legend
  const int bottom = static_cast<int>(std::ceil(kTickLen + kTick + kLabel + 4 * kPad));
  right_ = colorbar_label.empty()
               ? static_cast<int>(2 * kPad)
               : static_cast<int>(std::ceil(3 * kPad + kBarWidth + kTickLen +
                                            measure.TextWidth("10⁻⁰⁰", kTick) + kLabel + 2 * kPad));
  width_ = layout_.left + g.nx() * scale + right_;
  height_ = layout_.top + g.ny() * scale + bottom;
  canvas_ = std::make_unique<CairoCanvas>(width_, height_);
  canvas_->DrawCells(cells, layout_.left, layout_.top, scale);
  canvas_->SetColor(kBlack);
  if (!caption.empty()) canvas_->Text(layout_.left, 2 * kPad + kLabel * 0.8, caption, kLabel);
}

double MapFigure::PixelX(double x) const {
  return layout_.left + (x - map_.geometry.origin_x()) / map_.geometry.xy_res() * layout_.scale;
}

double MapFigure::PixelY(double y) const {
  return layout_.top + layout_.ny * layout_.scale -
         (y - map_.geometry.origin_y()) / map_.geometry.xy_res() * layout_.scale;
}

void MapFigure::DrawPose(const Pose2& pose, Rgb c) {
  StrokePose(*canvas_, PixelX(pose.x), PixelY(pose.y), std::max(6.0, 1.5 * layout_.scale),
             pose.theta, c);
}

void MapFigure::AddLegend(const std::string& name, Rgb c, LegendMark mark) {
  legend_.push_back({name, {c, mark}});
}

void MapFigure::DrawLogColorbar(double low, double high) {
  std::vector<std::pair<double, std::string>> ticks;
  if (high > low) {
    for (int k = static_cast<int>(std::ceil(low)); k <= static_cast<int>(std::floor(high)); ++k)
      ticks.push_back({k, PowerOfTen(k)});
  }
  DrawColorbar(low, high, ticks);
}

void MapFigure::DrawLinearColorbar(double low, double high) {
  std::vector<std::pair<double, std::string>> ticks;
  if (high > low) {
    const double step = NiceStep((high - low) / 5);
    for (double v = std::ceil(low / step) * step; v <= high + 1e-9 * step; v += step) {
      char text[32];
      std::snprintf(text, sizeof(text), "%g", std::fabs(v) < 1e-9 * step ? 0.0 : v);
      ticks.push_back({v, text});
    }
  }
  DrawColorbar(low, high, ticks);
}

void MapFigure::DrawColorbar(double low, double high,
                             const std::vector<std::pair<double, std::string>>& ticks) {
  const int ph = layout_.ny * layout_.scale, top = layout_.top;
  const double x = layout_.left + map_.geometry.nx() * layout_.scale + 3 * kPad;
  canvas_->Draw([x, top, ph](cairo_t* cr) {
    // One gradient through the ramp, bottom to top: seamless in PDF and SVG too.
    constexpr int kStops = 32;
    cairo_pattern_t* ramp = cairo_pattern_create_linear(0, top + ph, 0, top);
    for (int k = 0; k <= kStops; ++k) {
      const Rgb c = RampColor(static_cast<double>(k) / kStops);
      cairo_pattern_add_color_stop_rgb(ramp, static_cast<double>(k) / kStops, c.r / 255.0,
                                       c.g / 255.0, c.b / 255.0);
    }
    cairo_set_source(cr, ramp);
    cairo_rectangle(cr, x, top, kBarWidth, ph);
    cairo_fill(cr);
    cairo_pattern_destroy(ramp);
  });
  canvas_->SetColor(kBlack);
  canvas_->Draw([x, top, ph](cairo_t* cr) {
    cairo_set_line_width(cr, 1);
    cairo_rectangle(cr, x - 0.5, top - 0.5, kBarWidth + 1, ph + 1);
    cairo_stroke(cr);
  });
  for (const auto& [value, text] : ticks) {
    const double y = std::round(top + (high - value) / (high - low) * ph) + 0.5;
    canvas_->Draw([x, y](cairo_t* cr) {
      cairo_move_to(cr, x + kBarWidth, y);
      cairo_line_to(cr, x + kBarWidth + kTickLen, y);
      cairo_stroke(cr);
    });
    canvas_->Text(x + kBarWidth + kTickLen + 2, y + kTick * 0.35, text, kTick);
  }
  canvas_->TextUp(width_ - kPad - kLabel * 0.3, layout_.top + ph / 2.0, colorbar_label_, kLabel);
}

void MapFigure::SetAxisLabels(const std::string& x_label, const std::string& y_label) {
  x_label_ = x_label;
  y_label_ = y_label;
}

Figure MapFigure::Finish() {
  const GridGeometry& g = map_.geometry;
  const int pw = g.nx() * layout_.scale, ph = g.ny() * layout_.scale;
  const int left = layout_.left, top = layout_.top;
  const bool world = WorldAxes(map_);
  const double x0 = g.origin_x() + (world ? map_.map_to_world.x : 0);
  const double y0 = g.origin_y() + (world ? map_.map_to_world.y : 0);
  const double width_m = g.nx() * g.xy_res(), height_m = g.ny() * g.xy_res();
  const double step = NiceStep(std::max(width_m, height_m) / 6);
  const auto px = [&](double x) { return left + (x - x0) / g.xy_res() * layout_.scale; };
  const auto py = [&](double y) { return top + ph - (y - y0) / g.xy_res() * layout_.scale; };

  // Frame and ticks in metres.
  canvas_->SetColor(kBlack);
  canvas_->Draw([left, top, pw, ph](cairo_t* cr) {
    cairo_set_line_width(cr, 1);
    cairo_rectangle(cr, left - 0.5, top - 0.5, pw + 1, ph + 1);
    cairo_stroke(cr);
  });
  for (double v = std::ceil(x0 / step) * step; v <= x0 + width_m + 1e-9; v += step) {
    const double x = std::round(px(v)) + 0.5;
    canvas_->Draw([x, y = top + ph](cairo_t* cr) {
      cairo_move_to(cr, x, y);
      cairo_line_to(cr, x, y + kTickLen);
      cairo_stroke(cr);
    });
    canvas_->Text(x, top + ph + kTickLen + kPad / 2 + kTick, Metres(v), kTick, 0.5);
  }
  for (double v = std::ceil(y0 / step) * step; v <= y0 + height_m + 1e-9; v += step) {
    const double y = std::round(py(v)) + 0.5;
    canvas_->Draw([left, y](cairo_t* cr) {
      cairo_move_to(cr, left - kTickLen, y);
      cairo_line_to(cr, left, y);
      cairo_stroke(cr);
    });
    canvas_->Text(left - kTickLen - kPad / 2, y + kTick * 0.35, Metres(v), kTick, 1);
  }
  const std::string frame = world ? "" : " (grid frame)";
  canvas_->Text(left + pw / 2.0, top + ph + kTickLen + kTick + 2 * kPad + kLabel, x_label_ + frame,
                kLabel, 0.5);
  canvas_->TextUp(kPad + kLabel * 0.8, top + ph / 2.0, y_label_ + frame, kLabel);

  // Scale bar, bottom left inside the map, on a white ground.
  const double bar_m = NiceStep(width_m / 5);
  const double bar_px = bar_m / g.xy_res() * layout_.scale;
  if (bar_px >= 20 && ph >= 40) {
    const std::string text = Metres(bar_m) + " m";
    const double box_w = std::max(bar_px, canvas_->TextWidth(text, kTick)) + 2 * kPad;
    const double box_h = kTick + 3 * kPad + 4;
    const double bx = left + kPad, by = top + ph - kPad - box_h;
    canvas_->SetColor(kWhite, 0.85);
    canvas_->Draw([bx, by, box_w, box_h](cairo_t* cr) {
      cairo_rectangle(cr, bx, by, box_w, box_h);
      cairo_fill(cr);
    });
    canvas_->SetColor(kBlack);
    canvas_->Draw([bx, by, bar_px](cairo_t* cr) {
      cairo_rectangle(cr, bx + kPad, by + kTick + 2 * kPad, bar_px, 4);
      cairo_fill(cr);
    });
    canvas_->Text(bx + kPad + bar_px / 2, by + kPad + kTick * 0.8, text, kTick, 0.5);
  }

  // The legend, right-aligned above the map (the caption is on its left), last entry rightmost.
  double lx = left + pw;
  const double ly = 2 * kPad + kLabel * 0.45;
  for (auto entry = legend_.rbegin(); entry != legend_.rend(); ++entry) {
    const auto& [name, style] = *entry;
    lx -= canvas_->TextWidth(name, kTick);
    canvas_->SetColor(kBlack);
    canvas_->Text(lx, ly + kTick * 0.35, name, kTick);
    if (style.second == LegendMark::kPose) {
      lx -= kPad + 7;
      StrokePose(*canvas_, lx, ly + 2, 4, kFullTurn / 4, style.first);  // heading up
      lx -= 7 + 3 * kPad;
    } else {
      lx -= kPad + 20;
      canvas_->SetColor(style.first);
      canvas_->Draw([lx, ly](cairo_t* cr) {
        cairo_set_line_width(cr, 2.5);
        cairo_move_to(cr, lx, ly);
        cairo_line_to(cr, lx + 20, ly);
        cairo_stroke(cr);
      });
      lx -= 3 * kPad;
    }
  }
  return canvas_->ToFigure();
}

}  // namespace amloc
