#include "engine/io/belief_picture.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <tuple>
#include <vector>

#include "engine/io/cairo_canvas.h"
#include "engine/io/colormap.h"

namespace amloc {

namespace {

constexpr double kFullTurn = 6.283185307179586;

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

// Strokes a pose marker: a ring and a tick from the centre along the heading.
void DrawPose(CairoCanvas& canvas, double cx, double cy, double radius, double heading, Rgb c) {
  cairo_t* cr = canvas.cr();
  canvas.SetColor(c);
  cairo_set_line_width(cr, std::max(3.0, radius / 4));
  cairo_new_sub_path(cr);
  cairo_arc(cr, cx, cy, radius, 0, kFullTurn);
  cairo_stroke(cr);
  cairo_move_to(cr, cx, cy);  // image y points down, so the heading's sin flips
  cairo_line_to(cr, cx + 2 * radius * std::cos(heading), cy - 2 * radius * std::sin(heading));
  cairo_stroke(cr);
}

}  // namespace

Result<RgbImage> RenderBeliefPicture(const Belief& belief, const GridMap& map,
                                     const BeliefPictureOptions& options,
                                     BeliefPictureLayout* layout_out) {
  const GridGeometry& g = belief.geometry();
  const int nx = g.nx(), ny = g.ny();
  if (map.geometry.nx() != nx || map.geometry.ny() != ny ||
      map.free.size() < map.geometry.slice_stride()) {
    return MakeError("", 0, "map",
                     "map grid (" + std::to_string(map.geometry.nx()) + " x " +
                         std::to_string(map.geometry.ny()) + ") does not match the belief (" +
                         std::to_string(nx) + " x " + std::to_string(ny) + ")");
  }
  if (options.scale < 0 || (options.scale == 0 && options.target_size <= 0)) {
    return MakeError("", 0, "scale", "must be positive");
  }
  if (!(options.decades > 0)) return MakeError("", 0, "decades", "must be positive");
  const int scale =
      options.scale > 0 ? options.scale : std::max(1, options.target_size / std::max(nx, ny));

  // Reduce over θ in double, slice by slice so memory streams with unit stride.
  std::vector<double> marginal(static_cast<std::size_t>(nx) * ny, 0.0);
  for (int it = 0; it < g.ntheta(); ++it) {
    for (int iy = 0; iy < ny; ++iy) {
      const float* row = belief.Row(it, iy);
      double* out = &marginal[static_cast<std::size_t>(iy) * nx];
      for (int ix = 0; ix < nx; ++ix) {
        if (options.reduction == ThetaReduction::kSum) {
          out[ix] += row[ix];
        } else {
          out[ix] = std::max(out[ix], static_cast<double>(row[ix]));
        }
      }
    }
  }
  double peak = 0;
  for (int iy = 0; iy < ny; ++iy) {
    for (int ix = 0; ix < nx; ++ix) {
      if (map.IsFree(ix, iy))
        peak = std::max(peak, marginal[static_cast<std::size_t>(iy) * nx + ix]);
    }
  }
  RgbImage cells(nx * scale, ny * scale, kWhite);
  for (int iy = 0; iy < ny; ++iy) {
    for (int ix = 0; ix < nx; ++ix) {
      Rgb c = kPictureObstacle;
      if (map.IsFree(ix, iy)) {
        const double v = marginal[static_cast<std::size_t>(iy) * nx + ix];
        const double t = peak > 0 && v > 0 ? 1.0 + std::log10(v / peak) / options.decades : -1;
        c = t > 0 ? RampColor(t) : kWhite;
      }
      cells.FillRect(ix * scale, (ny - 1 - iy) * scale, scale, scale, c);
    }
  }

  // Layout around the map area: y ticks and label left, caption above, x ticks,
  // label and legend below, the colorbar right.
  const double tick = 12, label = 13, pad = 6, tick_len = 5, bar_w = 16;
  const Pose2& to_world = map.map_to_world;
  const bool world = to_world.theta == 0;  // else the axes are the grid frame's
  const double x0 = g.origin_x() + (world ? to_world.x : 0);
  const double y0 = g.origin_y() + (world ? to_world.y : 0);
  const double width_m = nx * g.xy_res(), height_m = ny * g.xy_res();
  const double step = NiceStep(std::max(width_m, height_m) / 6);
  CairoCanvas measure(1, 1);
  double tick_w = 0;
  for (double v = std::ceil(y0 / step) * step; v <= y0 + height_m + 1e-9; v += step)
    tick_w = std::max(tick_w, measure.TextWidth(Metres(v), tick));
  const std::string bar_label = options.reduction == ThetaReduction::kSum
                                    ? "P(x, y) per cell, summed over θ"
                                    : "P(x, y, θ) per cell, max over θ";
  const int left = static_cast<int>(std::ceil(pad + label + pad + tick_w + tick_len));
  const int top = static_cast<int>(options.caption.empty() ? 2 * pad : label + 3 * pad);
  const int bottom = static_cast<int>(std::ceil(tick_len + tick + label + 4 * pad));
  const int right = static_cast<int>(
      std::ceil(3 * pad + bar_w + tick_len + measure.TextWidth("10⁻⁰⁰", tick) + label + 2 * pad));
  const int pw = nx * scale, ph = ny * scale;
  CairoCanvas canvas(left + pw + right, top + ph + bottom);
  cairo_t* cr = canvas.cr();
  canvas.Blit(cells, left, top);
  const auto px = [&](double x) { return left + (x - x0) / g.xy_res() * scale; };
  const auto py = [&](double y) { return top + ph - (y - y0) / g.xy_res() * scale; };

  // Frame and ticks in metres.
  canvas.SetColor(kBlack);
  cairo_set_line_width(cr, 1);
  cairo_rectangle(cr, left - 0.5, top - 0.5, pw + 1, ph + 1);
  cairo_stroke(cr);
  for (double v = std::ceil(x0 / step) * step; v <= x0 + width_m + 1e-9; v += step) {
    const double x = std::round(px(v)) + 0.5;
    cairo_move_to(cr, x, top + ph);
    cairo_line_to(cr, x, top + ph + tick_len);
    cairo_stroke(cr);
    canvas.Text(x, top + ph + tick_len + pad / 2 + tick, Metres(v), tick, 0.5);
  }
  for (double v = std::ceil(y0 / step) * step; v <= y0 + height_m + 1e-9; v += step) {
    const double y = std::round(py(v)) + 0.5;
    cairo_move_to(cr, left - tick_len, y);
    cairo_line_to(cr, left, y);
    cairo_stroke(cr);
    canvas.Text(left - tick_len - pad / 2, y + tick * 0.35, Metres(v), tick, 1);
  }
  const std::string frame = world ? "" : " (grid frame)";
  canvas.Text(left + pw / 2.0, top + ph + tick_len + tick + 2 * pad + label, "x (m)" + frame, label,
              0.5);
  canvas.TextUp(pad + label * 0.8, top + ph / 2.0, "y (m)" + frame, label);
  if (!options.caption.empty()) canvas.Text(left, 2 * pad + label * 0.8, options.caption, label);

  // Scale bar, bottom left inside the map, on a white ground.
  const double bar_m = NiceStep(width_m / 5);
  const double bar_px = bar_m / g.xy_res() * scale;
  if (bar_px >= 20 && ph >= 40) {
    const std::string text = Metres(bar_m) + " m";
    const double box_w = std::max(bar_px, canvas.TextWidth(text, tick)) + 2 * pad;
    const double bx = left + pad, by = top + ph - pad - (tick + 3 * pad + 4);
    canvas.SetColor(kWhite, 0.85);
    cairo_rectangle(cr, bx, by, box_w, tick + 3 * pad + 4);
    cairo_fill(cr);
    canvas.SetColor(kBlack);
    cairo_rectangle(cr, bx + pad, by + tick + 2 * pad, bar_px, 4);
    cairo_fill(cr);
    canvas.Text(bx + pad + bar_px / 2, by + pad + tick * 0.8, text, tick, 0.5);
  }

  // Markers, then their legend below the map at the right.
  const double radius = std::max(6.0, 1.5 * scale);
  const auto marker = [&](const Pose2& pose, Rgb c) {
    DrawPose(canvas, left + (pose.x - g.origin_x()) / g.xy_res() * scale,
             top + ph - (pose.y - g.origin_y()) / g.xy_res() * scale, radius, pose.theta, c);
  };
  if (options.estimate) marker(*options.estimate, kPictureEstimate);
  if (options.truth) marker(*options.truth, kPictureTruth);
  double lx = left + pw;
  const double ly = top + ph + tick_len + tick + 2 * pad + label * 0.65;
  for (const auto& [shown, name, c] :
       {std::tuple{options.estimate.has_value(), "estimate", kPictureEstimate},
        std::tuple{options.truth.has_value(), "truth", kPictureTruth}}) {
    if (!shown) continue;
    lx -= canvas.TextWidth(name, tick);
    canvas.SetColor(kBlack);
    canvas.Text(lx, ly + tick * 0.35, name, tick);
    lx -= pad + 7;
    DrawPose(canvas, lx, ly + 2, 4, kFullTurn / 4, c);  // heading up: clear of the name
    lx -= 7 + 3 * pad;
  }

  // Colorbar: the ramp from `decades` below the peak (bottom) to the peak (top).
  const double cb_x = left + pw + 3 * pad;
  for (int row = 0; row < ph; ++row) {
    canvas.SetColor(RampColor(1.0 - (row + 0.5) / ph));
    cairo_rectangle(cr, cb_x, top + row, bar_w, 1);
    cairo_fill(cr);
  }
  canvas.SetColor(kBlack);
  cairo_rectangle(cr, cb_x - 0.5, top - 0.5, bar_w + 1, ph + 1);
  cairo_stroke(cr);
  if (peak > 0) {
    const double top_decade = std::log10(peak);
    for (int k = static_cast<int>(std::ceil(top_decade - options.decades));
         k <= static_cast<int>(std::floor(top_decade)); ++k) {
      const double y = std::round(top + (top_decade - k) / options.decades * ph) + 0.5;
      cairo_move_to(cr, cb_x + bar_w, y);
      cairo_line_to(cr, cb_x + bar_w + tick_len, y);
      cairo_stroke(cr);
      canvas.Text(cb_x + bar_w + tick_len + 2, y + tick * 0.35, PowerOfTen(k), tick);
    }
  }
  canvas.TextUp(left + pw + right - pad - label * 0.3, top + ph / 2.0, bar_label, label);
  if (layout_out != nullptr) *layout_out = BeliefPictureLayout{left, top, scale, ny};
  return canvas.ToImage();
}

}  // namespace amloc
