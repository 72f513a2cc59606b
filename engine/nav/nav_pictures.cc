#include "engine/nav/nav_pictures.h"

#include <algorithm>
#include <cmath>

#include "engine/io/map_figure.h"

namespace amloc {
namespace {

constexpr Rgb kMissing{200, 225, 255};
constexpr Rgb kRobot{220, 0, 0};
constexpr Rgb kChoice{0, 170, 0};
constexpr Rgb kMarker{0, 0, 220};

// Pixel centre of target (ia, il): ahead is up, left is left.
void TargetPixel(const TargetGrid& t, int ia, int il, int scale, int* px, int* py) {
  *px = (t.n() - 1 - il) * scale + scale / 2;
  *py = (t.n() - 1 - ia) * scale + scale / 2;
}

}  // namespace

RgbImage RenderTargetField(const NavDecision& decision, const std::vector<float>& values,
                           bool mark_choice, int scale) {
  const TargetGrid& t = decision.targets;
  scale = std::max(1, scale);
  RgbImage image(t.n() * scale, t.n() * scale, kWhite);
  float lo = 0, hi = 0;
  bool any = false;
  for (float v : values) {
    if (!std::isfinite(v)) continue;
    lo = any ? std::min(lo, v) : v;
    hi = any ? std::max(hi, v) : v;
    any = true;
  }
  const float span = hi > lo ? hi - lo : 1.0f;
  for (int il = 0; il < t.n(); ++il) {
    for (int ia = 0; ia < t.n(); ++ia) {
      const float v = values[t.Index(ia, il)];
      Rgb c = kMissing;
      if (std::isfinite(v)) {
        const auto grey = static_cast<std::uint8_t>(std::lround(255.0 * (1.0 - (v - lo) / span)));
        c = Rgb{grey, grey, grey};
      }
      int px, py;
      TargetPixel(t, ia, il, scale, &px, &py);
      image.FillRect(px - scale / 2, py - scale / 2, scale, scale, c);
    }
  }
  int ox, oy;
  TargetPixel(t, t.center(), t.center(), scale, &ox, &oy);
  if (mark_choice && decision.found) {
    for (std::size_t i = 1; i < decision.path.size(); ++i) {
      int x0, y0, x1, y1;
      TargetPixel(t, decision.path[i - 1].ia, decision.path[i - 1].il, scale, &x0, &y0);
      TargetPixel(t, decision.path[i].ia, decision.path[i].il, scale, &x1, &y1);
      image.DrawLine(x0, y0, x1, y1, kChoice, 2);
    }
    int tx, ty;
    TargetPixel(t, decision.best_ia, decision.best_il, scale, &tx, &ty);
    image.DrawCircle(tx, ty, 2 * scale, kChoice, 2);
  }
  image.DrawCircle(ox, oy, 2 * scale, kRobot, 2);
  image.DrawLine(ox, oy, ox, oy - 4 * scale, kRobot, 2);
  return image;
}

RgbImage RenderPathOnMap(const GridMap& grid_map, const std::vector<PathPoint>& truth,
                         const std::vector<PathPoint>& estimate,
                         std::optional<std::size_t> localized_from,
                         const std::vector<NavTargetMark>& targets) {
  const GridGeometry& g = grid_map.geometry;
  const int scale = std::max(1, 800 / std::max(g.nx(), g.ny()));
  RgbImage cells(g.nx() * scale, g.ny() * scale, kWhite);
  for (int iy = 0; iy < g.ny(); ++iy) {
    for (int ix = 0; ix < g.nx(); ++ix) {
      if (!grid_map.IsFree(ix, iy))
        cells.FillRect(ix * scale, (g.ny() - 1 - iy) * scale, scale, scale, Rgb{96, 96, 96});
    }
  }
  MapFigure figure(grid_map, scale, cells, "", "");
  CairoCanvas& canvas = figure.canvas();
  cairo_t* cr = canvas.cr();
  const auto stroke = [&](const std::vector<PathPoint>& path, std::size_t first, Rgb c) {
    canvas.SetColor(c);
    cairo_set_line_width(cr, 2.5);
    for (std::size_t i = first; i < path.size(); ++i) {
      const double x = figure.PixelX(path[i].x), y = figure.PixelY(path[i].y);
      i == first ? cairo_move_to(cr, x, y) : cairo_line_to(cr, x, y);
    }
    cairo_stroke(cr);
  };
  for (std::size_t k = 0; k < targets.size(); ++k) {
    const double fx = figure.PixelX(targets[k].from.x), fy = figure.PixelY(targets[k].from.y);
    const double tx = figure.PixelX(targets[k].target.x), ty = figure.PixelY(targets[k].target.y);
    canvas.SetColor(kMarker);
    cairo_set_line_width(cr, 1.2);
    const double dash = 4;
    cairo_set_dash(cr, &dash, 1, 0);
    cairo_move_to(cr, fx, fy);
    cairo_line_to(cr, tx, ty);
    cairo_stroke(cr);
    cairo_set_dash(cr, nullptr, 0, 0);
    cairo_arc(cr, tx, ty, 8, 0, 6.283185307179586);
    cairo_fill(cr);
    canvas.SetColor(kWhite);
    canvas.Text(tx, ty + 4, std::to_string(k + 1), 11, 0.5, true);
  }
  if (localized_from && *localized_from < estimate.size())
    stroke(estimate, *localized_from, kRobot);
  stroke(truth, 0, kChoice);
  if (!truth.empty()) {
    canvas.SetColor(kChoice);
    cairo_arc(cr, figure.PixelX(truth.front().x), figure.PixelY(truth.front().y), 6, 0,
              6.283185307179586);
    cairo_fill(cr);
  }
  figure.AddLegend("true path (dot: start)", kChoice, LegendMark::kLine);
  figure.AddLegend("estimate, once localized", kRobot, LegendMark::kLine);
  figure.AddLegend("targets, in order", kMarker, LegendMark::kLine);
  return figure.Finish();
}

}  // namespace amloc
