#include "engine/nav/nav_pictures.h"

#include <algorithm>
#include <cmath>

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
                         const std::vector<PathPoint>& markers, int scale) {
  const GridGeometry& g = grid_map.geometry;
  scale = std::max(1, scale);
  RgbImage image(g.nx() * scale, g.ny() * scale, kWhite);
  for (int iy = 0; iy < g.ny(); ++iy) {
    for (int ix = 0; ix < g.nx(); ++ix) {
      if (!grid_map.IsFree(ix, iy)) {
        image.FillRect(ix * scale, (g.ny() - 1 - iy) * scale, scale, scale, Rgb{90, 90, 90});
      }
    }
  }
  const auto pixel = [&](const PathPoint& p, int* px, int* py) {
    *px = static_cast<int>(std::lround((p.x - g.origin_x()) / g.xy_res() * scale));
    *py = static_cast<int>(std::lround(g.ny() * scale - (p.y - g.origin_y()) / g.xy_res() * scale));
  };
  const auto draw = [&](const std::vector<PathPoint>& path, Rgb c) {
    for (std::size_t i = 1; i < path.size(); ++i) {
      int x0, y0, x1, y1;
      pixel(path[i - 1], &x0, &y0);
      pixel(path[i], &x1, &y1);
      image.DrawLine(x0, y0, x1, y1, c, 2);
    }
  };
  draw(estimate, kRobot);
  draw(truth, kChoice);
  for (const PathPoint& p : markers) {
    int x, y;
    pixel(p, &x, &y);
    image.DrawCircle(x, y, 2 * scale, kMarker, 2);
  }
  if (!truth.empty()) {
    int x, y;
    pixel(truth.front(), &x, &y);
    image.DrawCircle(x, y, 3 * scale, kChoice, 2, true);
  }
  return image;
}

}  // namespace amloc
