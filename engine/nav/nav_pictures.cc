#include "engine/nav/nav_pictures.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include "engine/io/colormap.h"
#include "engine/io/map_figure.h"

namespace amloc {
namespace {

constexpr Rgb kMissing{215, 222, 232};  // no value: not a candidate, unreachable
constexpr Rgb kRobot{220, 0, 0};
constexpr Rgb kChoice{0, 170, 0};
constexpr Rgb kMarker{0, 0, 220};
constexpr double kFullTurn = 6.283185307179586;

// Strokes the polyline through `points` (pixels) on `canvas`, 2.5 pixels wide.
void StrokePolyline(CairoCanvas& canvas, std::vector<std::pair<double, double>> points) {
  canvas.Draw([points = std::move(points)](cairo_t* cr) {
    cairo_set_line_width(cr, 2.5);
    for (std::size_t i = 0; i < points.size(); ++i) {
      i == 0 ? cairo_move_to(cr, points[i].first, points[i].second)
             : cairo_line_to(cr, points[i].first, points[i].second);
    }
    cairo_stroke(cr);
  });
}

// Fills a disc of `radius` pixels at pixel (x, y) on `canvas`.
void FillDisc(CairoCanvas& canvas, double x, double y, double radius) {
  canvas.Draw([x, y, radius](cairo_t* cr) {
    cairo_arc(cr, x, y, radius, 0, kFullTurn);
    cairo_fill(cr);
  });
}

}  // namespace

Figure RenderTargetField(const NavDecision& decision, const std::vector<float>& values,
                         bool mark_choice, const std::string& label) {
  const TargetGrid& t = decision.targets;
  const int n = t.n(), scale = 4;
  // A grid of the target points: cell (ix, iy) is the target right = (ix − centre)
  // spacings, ahead = (iy − centre) spacings, so il = n − 1 − ix and ia = iy.
  GridMap frame;
  const double half = (t.center() + 0.5) * t.spacing();
  frame.geometry = GridGeometry::Create(-half, -half, t.spacing(), n, n, 1).value();
  float lo = 0, hi = 0;
  bool any = false;
  for (float v : values) {
    if (!std::isfinite(v)) continue;
    lo = any ? std::min(lo, v) : v;
    hi = any ? std::max(hi, v) : v;
    any = true;
  }
  const float span = hi > lo ? hi - lo : 1.0f;
  RgbImage cells(n, n, kWhite);
  for (int iy = 0; iy < n; ++iy) {
    for (int ix = 0; ix < n; ++ix) {
      const float v = values[t.Index(iy, n - 1 - ix)];
      const Rgb c = std::isfinite(v) ? RampColor((v - lo) / span) : kMissing;
      cells.SetPixel(ix, n - 1 - iy, c);
    }
  }
  MapFigure figure(frame, scale, cells, "", label);
  figure.SetAxisLabels("right of the robot (m)", "ahead (m)");
  const auto point = [&](int ia, int il) { return Pose2{-t.Left(il), t.Ahead(ia), 0}; };
  if (mark_choice && decision.found) {
    figure.canvas().SetColor(kChoice);
    std::vector<std::pair<double, double>> path;
    for (const auto& step : decision.path) {
      const Pose2 p = point(step.ia, step.il);
      path.push_back({figure.PixelX(p.x), figure.PixelY(p.y)});
    }
    StrokePolyline(figure.canvas(), std::move(path));
    Pose2 target = point(decision.best_ia, decision.best_il);
    target.theta = 1.5707963267948966;
    figure.DrawPose(target, kChoice);
    figure.AddLegend("chosen target and path", kChoice, LegendMark::kLine);
  }
  figure.DrawPose(Pose2{0, 0, 1.5707963267948966}, kRobot);
  figure.AddLegend("robot", kRobot, LegendMark::kPose);
  if (any) {
    figure.DrawLinearColorbar(lo, hi);
  } else {
    figure.DrawLinearColorbar(0, 0);
  }
  return figure.Finish();
}

Figure RenderPathOnMap(const GridMap& grid_map, const std::vector<PathPoint>& truth,
                       const std::vector<PathPoint>& estimate,
                       std::optional<std::size_t> localized_from,
                       const std::vector<NavTargetMark>& targets) {
  const GridGeometry& g = grid_map.geometry;
  const int scale = std::max(1, 800 / std::max(g.nx(), g.ny()));
  RgbImage cells(g.nx(), g.ny(), kWhite);
  for (int iy = 0; iy < g.ny(); ++iy) {
    for (int ix = 0; ix < g.nx(); ++ix) {
      if (!grid_map.IsFree(ix, iy)) cells.SetPixel(ix, g.ny() - 1 - iy, Rgb{96, 96, 96});
    }
  }
  MapFigure figure(grid_map, scale, cells, "", "");
  CairoCanvas& canvas = figure.canvas();
  const auto stroke = [&](const std::vector<PathPoint>& path, std::size_t first, Rgb c) {
    canvas.SetColor(c);
    std::vector<std::pair<double, double>> pixels;
    for (std::size_t i = first; i < path.size(); ++i)
      pixels.push_back({figure.PixelX(path[i].x), figure.PixelY(path[i].y)});
    StrokePolyline(canvas, std::move(pixels));
  };
  for (std::size_t k = 0; k < targets.size(); ++k) {
    const double fx = figure.PixelX(targets[k].from.x), fy = figure.PixelY(targets[k].from.y);
    const double tx = figure.PixelX(targets[k].target.x), ty = figure.PixelY(targets[k].target.y);
    canvas.SetColor(kMarker);
    canvas.Draw([fx, fy, tx, ty](cairo_t* cr) {
      cairo_set_line_width(cr, 1.2);
      const double dash = 4;
      cairo_set_dash(cr, &dash, 1, 0);
      cairo_move_to(cr, fx, fy);
      cairo_line_to(cr, tx, ty);
      cairo_stroke(cr);
      cairo_set_dash(cr, nullptr, 0, 0);
    });
    FillDisc(canvas, tx, ty, 8);
    canvas.SetColor(kWhite);
    canvas.Text(tx, ty + 4, std::to_string(k + 1), 11, 0.5, true);
  }
  if (localized_from && *localized_from < estimate.size())
    stroke(estimate, *localized_from, kRobot);
  stroke(truth, 0, kChoice);
  if (!truth.empty()) {
    canvas.SetColor(kChoice);
    FillDisc(canvas, figure.PixelX(truth.front().x), figure.PixelY(truth.front().y), 6);
  }
  figure.AddLegend("true path (dot: start)", kChoice, LegendMark::kLine);
  figure.AddLegend("estimate, once localized", kRobot, LegendMark::kLine);
  figure.AddLegend("targets, in order", kMarker, LegendMark::kLine);
  return figure.Finish();
}

}  // namespace amloc
