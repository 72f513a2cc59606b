#include "engine/io/plot.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <utility>

#include "engine/io/cairo_canvas.h"

namespace amloc {

namespace {

constexpr Rgb kPalette[] = {{31, 119, 180}, {255, 127, 14},  {44, 160, 44},
                            {214, 39, 40},  {148, 103, 189}, {140, 86, 75}};
constexpr Rgb kGridColor{225, 225, 225};

// One axis: the data range in plotted (possibly log10) units and its ticks.
struct Axis {
  bool log = false;
  double lo = std::numeric_limits<double>::infinity();
  double hi = -std::numeric_limits<double>::infinity();
  std::vector<double> ticks;  // plotted units

  bool Valid(double v) const { return std::isfinite(v) && (!log || v > 0); }
  double Map(double v) const { return log ? std::log10(v) : v; }
  void Include(double v) {
    if (!Valid(v)) return;
    lo = std::min(lo, Map(v));
    hi = std::max(hi, Map(v));
  }
  // Widens the range to whole ticks: 1, 2 or 5 × 10^k steps (linear), decades (log).
  void MakeTicks() {
    if (hi - lo < 1e-12 * std::max(1.0, std::fabs(hi))) {
      lo -= log ? 0.5 : std::max(1.0, std::fabs(lo) * 0.1);
      hi += log ? 0.5 : std::max(1.0, std::fabs(hi) * 0.1);
    }
    double step = 1;
    if (log) {
      lo = std::floor(lo);
      hi = std::ceil(hi);
      step = std::max(1.0, std::ceil((hi - lo) / 8));
    } else {
      const double raw = (hi - lo) / 5, mag = std::pow(10.0, std::floor(std::log10(raw)));
      const double f = raw / mag;
      step = (f < 1.5 ? 1 : f < 3 ? 2 : f < 7 ? 5 : 10) * mag;
      lo = std::floor(lo / step + 1e-9) * step;
      hi = std::ceil(hi / step - 1e-9) * step;
    }
    for (int k = 0; lo + k * step <= hi + step * 1e-6; ++k) ticks.push_back(lo + k * step);
    if (log && hi - lo <= 1) {  // within one decade: add 2× and 5× ticks
      for (double t = lo; t < hi; ++t) {
        for (double m : {2.0, 5.0}) ticks.push_back(t + std::log10(m));
      }
    }
  }
  // Returns the label of tick `t`: a plain number, or 10 to a superscript power
  // for decades beyond 10^-3 … 10^3.
  std::string Label(double t) const {
    const double decade = std::round(t);
    if (log && std::fabs(t - decade) < 1e-9 && (decade < -3 || decade > 3))
      return PowerOfTen(static_cast<int>(decade));
    double v = log ? std::pow(10.0, t) : t;
    if (!log && std::fabs(v) < 1e-9 * (hi - lo)) v = 0;
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.4g", v);
    return buf;
  }
};

// Strokes the segment from (x0, y0) to (x1, y1) on `canvas`.
void Segment(CairoCanvas& canvas, double x0, double y0, double x1, double y1) {
  canvas.Draw([x0, y0, x1, y1](cairo_t* cr) {
    cairo_move_to(cr, x0, y0);
    cairo_line_to(cr, x1, y1);
    cairo_stroke(cr);
  });
}

// Returns `c` mixed with white, `share` of `c` kept: an opaque tint for bands.
Rgb Tint(Rgb c, double share) {
  const auto mix = [share](std::uint8_t v) {
    return static_cast<std::uint8_t>(std::lround(255 - share * (255 - v)));
  };
  return Rgb{mix(c.r), mix(c.g), mix(c.b)};
}

}  // namespace

Result<Figure> RenderPlot(const std::vector<PlotSeries>& series, const PlotOptions& options) {
  Axis ax, ay;
  ax.log = options.log_x;
  ay.log = options.log_y;
  for (std::size_t s = 0; s < series.size(); ++s) {
    const PlotSeries& p = series[s];
    if (p.x.size() != p.y.size() || (!p.band.empty() && p.band.size() != p.y.size())) {
      return MakeError("", 0, "series " + std::to_string(s),
                       "x, y and band must have the same length");
    }
    for (std::size_t i = 0; i < p.x.size(); ++i) {
      if (!ax.Valid(p.x[i]) || !ay.Valid(p.y[i])) continue;
      ax.Include(p.x[i]);
      ay.Include(p.y[i]);
      if (!p.band.empty() && std::isfinite(p.band[i])) {
        ay.Include(p.y[i] + std::fabs(p.band[i]));
        ay.Include(p.y[i] - std::fabs(p.band[i]));
      }
    }
  }
  if (!(ax.lo <= ax.hi) || !(ay.lo <= ay.hi))
    return MakeError("", 0, "series", "no plottable point");
  ax.MakeTicks();
  ay.MakeTicks();

  CairoCanvas canvas(options.width, options.height);
  // Sizes follow the image: 13 px tick labels on an 800 × 500 plot.
  const double unit = std::max(0.5, std::min(options.width / 800.0, options.height / 500.0));
  const double tick_size = 13 * unit, label_size = 14 * unit, title_size = 15 * unit;
  const double pad = 6 * unit, tick_len = 5 * unit;

  // Layout: margins fit the tick labels, axis labels and title; the legend sits
  // to the right of the plot.
  double tick_w = 0;
  for (double t : ay.ticks) tick_w = std::max(tick_w, canvas.TextWidth(ay.Label(t), tick_size));
  double legend_w = 0;
  int legend_rows = 0;
  const double swatch = 24 * unit;
  if (options.legend) {
    for (const PlotSeries& p : series) {
      if (p.label.empty()) continue;
      legend_w = std::max(legend_w, swatch + pad + canvas.TextWidth(p.label, tick_size));
      ++legend_rows;
    }
    if (legend_rows > 0 && !options.band_note.empty())
      legend_w = std::max(legend_w, canvas.TextWidth(options.band_note, tick_size));
  }
  const double left =
      pad + (options.y_label.empty() ? 0 : label_size + pad) + tick_w + pad + tick_len;
  const double top = options.title.empty() ? 2 * pad : title_size + 3 * pad;
  const double bottom =
      tick_len + pad + tick_size + (options.x_label.empty() ? pad : 2 * pad + label_size);
  const double right = legend_rows > 0
                           ? 3 * pad + legend_w + pad
                           : pad + canvas.TextWidth(ax.Label(ax.ticks.back()), tick_size) / 2;
  const double pw = options.width - left - right, ph = options.height - top - bottom;
  if (pw < 20 || ph < 20) return MakeError("", 0, "size", "image too small for the plot");

  const auto px = [&](double t) { return left + (t - ax.lo) / (ax.hi - ax.lo) * pw; };
  const auto py = [&](double t) { return top + (1 - (t - ay.lo) / (ay.hi - ay.lo)) * ph; };
  const auto colour = [&](std::size_t s) {
    return series[s].color ? *series[s].color : kPalette[s % (sizeof kPalette / sizeof *kPalette)];
  };

  // Grid lines, tick marks and tick labels.
  canvas.Draw([](cairo_t* cr) { cairo_set_line_width(cr, 1); });
  for (double t : ax.ticks) {
    const double x = std::round(px(t)) + 0.5;
    canvas.SetColor(kGridColor);
    Segment(canvas, x, top, x, top + ph);
    canvas.SetColor(kBlack);
    Segment(canvas, x, top + ph, x, top + ph + tick_len);
    canvas.Text(x, top + ph + tick_len + pad / 2 + tick_size, ax.Label(t), tick_size, 0.5);
  }
  for (double t : ay.ticks) {
    const double y = std::round(py(t)) + 0.5;
    canvas.SetColor(kGridColor);
    Segment(canvas, left, y, left + pw, y);
    canvas.SetColor(kBlack);
    Segment(canvas, left - tick_len, y, left, y);
    canvas.Text(left - tick_len - pad / 2, y + tick_size * 0.35, ay.Label(t), tick_size, 1);
  }

  // Inside the frame: bands first (under every line), then the lines and markers.
  canvas.Draw([left, top, pw, ph](cairo_t* cr) {
    cairo_save(cr);
    cairo_rectangle(cr, left, top, pw, ph);
    cairo_clip(cr);
  });
  for (std::size_t s = 0; s < series.size(); ++s) {
    const PlotSeries& p = series[s];
    if (p.band.empty()) continue;
    canvas.SetColor(Tint(colour(s), 0.25));
    const auto edge = [&](std::size_t i, double sign) {  // y ± band, in pixels
      const double v = p.y[i] + sign * std::fabs(std::isfinite(p.band[i]) ? p.band[i] : 0.0);
      return ay.Valid(v) ? py(ay.Map(v)) : top + ph;
    };
    // One polygon per run of valid points (seamless): the upper edge out, the lower back.
    const auto valid = [&](std::size_t i) { return ax.Valid(p.x[i]) && ay.Valid(p.y[i]); };
    for (std::size_t first = 0; first < p.x.size();) {
      if (!valid(first)) {
        ++first;
        continue;
      }
      std::size_t last = first;
      while (last + 1 < p.x.size() && valid(last + 1)) ++last;
      std::vector<std::pair<double, double>> polygon;
      for (std::size_t i = first; i <= last; ++i)
        polygon.push_back({px(ax.Map(p.x[i])), edge(i, 1)});
      for (std::size_t i = last + 1; i-- > first;)
        polygon.push_back({px(ax.Map(p.x[i])), edge(i, -1)});
      canvas.Draw([polygon = std::move(polygon)](cairo_t* cr) {
        for (const auto& [x, y] : polygon) cairo_line_to(cr, x, y);
        cairo_close_path(cr);
        cairo_fill(cr);
      });
      first = last + 1;
    }
  }
  for (std::size_t s = 0; s < series.size(); ++s) {
    const PlotSeries& p = series[s];
    canvas.SetColor(colour(s));
    // The points in pixels, each with whether it starts a run (a gap breaks the line).
    struct Vertex {
      double x, y;
      bool starts_run;
    };
    std::vector<Vertex> line;
    bool drawing = false;
    for (std::size_t i = 0; i < p.x.size(); ++i) {
      if (!ax.Valid(p.x[i]) || !ay.Valid(p.y[i])) {
        drawing = false;
        continue;
      }
      line.push_back({px(ax.Map(p.x[i])), py(ay.Map(p.y[i])), !drawing});
      drawing = true;
    }
    canvas.Draw([line, width = 2.5 * unit, dash = 6 * unit, dashed = p.dashed,
                 radius = 3 * unit](cairo_t* cr) {
      cairo_set_line_width(cr, width);
      cairo_set_dash(cr, &dash, dashed ? 1 : 0, 0);
      for (const Vertex& v : line)
        v.starts_run ? cairo_move_to(cr, v.x, v.y) : cairo_line_to(cr, v.x, v.y);
      cairo_stroke(cr);
      cairo_set_dash(cr, nullptr, 0, 0);
      if (dashed) return;
      for (const Vertex& v : line) {
        cairo_arc(cr, v.x, v.y, radius, 0, 6.283185307179586);
        cairo_fill(cr);
      }
    });
  }
  canvas.Draw(cairo_restore);

  // Frame, labels, title, legend.
  canvas.SetColor(kBlack);
  canvas.Draw([left, top, pw, ph](cairo_t* cr) {
    cairo_set_line_width(cr, 1);
    cairo_rectangle(cr, std::round(left) + 0.5, std::round(top) + 0.5, std::round(pw),
                    std::round(ph));
    cairo_stroke(cr);
  });
  if (!options.title.empty())
    canvas.Text(left + pw / 2, 2 * pad + title_size * 0.8, options.title, title_size, 0.5, true);
  if (!options.x_label.empty())
    canvas.Text(left + pw / 2, options.height - pad - label_size * 0.25, options.x_label,
                label_size, 0.5);
  if (!options.y_label.empty())
    canvas.TextUp(pad + label_size * 0.8, top + ph / 2, options.y_label, label_size);
  if (legend_rows > 0) {
    const double row_h = tick_size * 1.6, lx = left + pw + 3 * pad;
    double y = top + row_h / 2;
    for (std::size_t s = 0; s < series.size(); ++s) {
      const PlotSeries& p = series[s];
      if (p.label.empty()) continue;
      if (!p.band.empty()) {
        canvas.SetColor(Tint(colour(s), 0.25));
        canvas.Draw([lx, y, swatch, tick_size](cairo_t* cr) {
          cairo_rectangle(cr, lx, y - tick_size * 0.5, swatch, tick_size);
          cairo_fill(cr);
        });
      }
      canvas.SetColor(colour(s));
      canvas.Draw(
          [lx, y, swatch, width = 2.5 * unit, dash = 6 * unit, dashed = p.dashed](cairo_t* cr) {
            cairo_set_line_width(cr, width);
            cairo_set_dash(cr, &dash, dashed ? 1 : 0, 0);
            cairo_move_to(cr, lx, y);
            cairo_line_to(cr, lx + swatch, y);
            cairo_stroke(cr);
            cairo_set_dash(cr, nullptr, 0, 0);
          });
      canvas.SetColor(kBlack);
      canvas.Text(lx + swatch + pad, y + tick_size * 0.35, p.label, tick_size);
      y += row_h;
    }
    if (!options.band_note.empty()) {
      canvas.SetColor(Rgb{90, 90, 90});
      canvas.Text(lx, y + tick_size * 0.35, options.band_note, tick_size);
    }
  }
  return canvas.ToFigure();
}

Status WritePlot(const std::string& path, const std::vector<PlotSeries>& series,
                 const PlotOptions& options, FigureFormat format) {
  Result<Figure> figure = RenderPlot(series, options);
  if (!figure.ok()) {
    Error e = figure.error();
    e.file = path;
    return e;
  }
  return figure.value().Write(path, format);
}

}  // namespace amloc
