#include "engine/io/plot.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "engine/io/bitmap_font.h"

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
  std::string Label(double t) const {
    double v = log ? std::pow(10.0, t) : t;
    if (!log && std::fabs(v) < 1e-9 * (hi - lo)) v = 0;
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.4g", v);
    return buf;
  }
};

}  // namespace

Result<RgbImage> RenderPlot(const std::vector<PlotSeries>& series, const PlotOptions& options) {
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

  // Layout: margins fit the tick labels, axis labels and title.
  const int fs = std::max(1, options.font_scale), text_h = kGlyphHeight * fs, pad = 4 * fs;
  int tick_w = 0;
  for (double t : ay.ticks) tick_w = std::max(tick_w, TextWidth(ay.Label(t), fs));
  const int left = pad + (options.y_label.empty() ? 0 : text_h + pad) + tick_w + pad + 2 * fs;
  const int top = options.title.empty() ? 2 * pad : text_h + 2 * pad;
  const int bottom = 2 * fs + pad + text_h + (options.x_label.empty() ? pad : 2 * pad + text_h);
  const int right = pad + TextWidth(ax.Label(ax.ticks.back()), fs) / 2 + pad;
  const int pw = options.width - left - right, ph = options.height - top - bottom;
  if (pw < 20 || ph < 20) return MakeError("", 0, "size", "image too small for the plot");

  const auto px = [&](double t) {
    return left + static_cast<int>(std::lround((t - ax.lo) / (ax.hi - ax.lo) * (pw - 1)));
  };
  const auto py = [&](double t) {
    return top + static_cast<int>(std::lround((1 - (t - ay.lo) / (ay.hi - ay.lo)) * (ph - 1)));
  };
  RgbImage image(options.width, options.height, kWhite);

  // Grid lines, tick marks and tick labels.
  for (double t : ax.ticks) {
    const int x = px(t);
    image.DrawLine(x, top, x, top + ph - 1, kGridColor);
    image.DrawLine(x, top + ph, x, top + ph + 2 * fs, kBlack);
    const std::string label = ax.Label(t);
    DrawText(image, x - TextWidth(label, fs) / 2, top + ph + 2 * fs + pad, label, kBlack, fs);
  }
  for (double t : ay.ticks) {
    const int y = py(t);
    image.DrawLine(left, y, left + pw - 1, y, kGridColor);
    image.DrawLine(left - 2 * fs, y, left - 1, y, kBlack);
    const std::string label = ay.Label(t);
    DrawText(image, left - 2 * fs - pad - TextWidth(label, fs), y - text_h / 2, label, kBlack, fs);
  }

  // Bands first (under every line), column by column between neighbouring points.
  const auto colour = [&](std::size_t s) {
    return series[s].color ? *series[s].color : kPalette[s % (sizeof kPalette / sizeof *kPalette)];
  };
  for (std::size_t s = 0; s < series.size(); ++s) {
    const PlotSeries& p = series[s];
    if (p.band.empty()) continue;
    const Rgb c = colour(s);
    const auto tint = [](std::uint8_t v) { return static_cast<std::uint8_t>(255 - (255 - v) / 4); };
    const Rgb light{tint(c.r), tint(c.g), tint(c.b)};
    const auto edge = [&](std::size_t i, double sign) {  // pixel row of y ± band
      const double v = p.y[i] + sign * std::fabs(std::isfinite(p.band[i]) ? p.band[i] : 0.0);
      return ay.Valid(v) ? py(std::clamp(ay.Map(v), ay.lo, ay.hi)) : top + ph - 1;
    };
    for (std::size_t i = 0; i + 1 < p.x.size(); ++i) {
      if (!ax.Valid(p.x[i]) || !ay.Valid(p.y[i]) || !ax.Valid(p.x[i + 1]) || !ay.Valid(p.y[i + 1]))
        continue;
      const int x0 = px(ax.Map(p.x[i])), x1 = px(ax.Map(p.x[i + 1]));
      const int hi0 = edge(i, 1), lo0 = edge(i, -1), hi1 = edge(i + 1, 1), lo1 = edge(i + 1, -1);
      for (int x = std::min(x0, x1); x <= std::max(x0, x1); ++x) {
        const double f = x1 == x0 ? 0.0 : static_cast<double>(x - x0) / (x1 - x0);
        const int ya = static_cast<int>(std::lround(hi0 + f * (hi1 - hi0)));
        const int yb = static_cast<int>(std::lround(lo0 + f * (lo1 - lo0)));
        image.FillRect(x, std::min(ya, yb), 1, std::abs(yb - ya) + 1, light);
      }
    }
  }
  for (std::size_t s = 0; s < series.size(); ++s) {
    const PlotSeries& p = series[s];
    bool have_prev = false;
    int prev_x = 0, prev_y = 0;
    for (std::size_t i = 0; i < p.x.size(); ++i) {
      if (!ax.Valid(p.x[i]) || !ay.Valid(p.y[i])) {
        have_prev = false;  // a gap breaks the line
        continue;
      }
      const int x = px(ax.Map(p.x[i])), y = py(ay.Map(p.y[i]));
      if (have_prev) image.DrawLine(prev_x, prev_y, x, y, colour(s), fs);
      image.FillRect(x - fs, y - fs, 2 * fs + 1, 2 * fs + 1, colour(s));  // point marker
      have_prev = true;
      prev_x = x;
      prev_y = y;
    }
  }

  // Frame, labels, title, legend.
  image.DrawLine(left - 1, top - 1, left + pw, top - 1, kBlack);
  image.DrawLine(left - 1, top + ph, left + pw, top + ph, kBlack);
  image.DrawLine(left - 1, top - 1, left - 1, top + ph, kBlack);
  image.DrawLine(left + pw, top - 1, left + pw, top + ph, kBlack);
  if (!options.title.empty()) {
    DrawText(image, left + (pw - TextWidth(options.title, fs)) / 2, pad, options.title, kBlack, fs);
  }
  if (!options.x_label.empty()) {
    DrawText(image, left + (pw - TextWidth(options.x_label, fs)) / 2, options.height - pad - text_h,
             options.x_label, kBlack, fs);
  }
  if (!options.y_label.empty()) {
    DrawTextVertical(image, pad, top + (ph + TextWidth(options.y_label, fs)) / 2, options.y_label,
                     kBlack, fs);
  }
  if (options.legend) {
    int width = 0, rows = 0;
    for (const PlotSeries& p : series) {
      if (p.label.empty()) continue;
      width = std::max(width, TextWidth(p.label, fs));
      ++rows;
    }
    if (rows > 0) {
      const int swatch = 6 * fs, row_h = text_h + pad;
      const int box_w = pad + swatch + pad + width + pad, box_h = rows * row_h + pad;
      const int bx = left + pw - box_w - pad, by = top + pad;
      image.FillRect(bx, by, box_w, box_h, kWhite);
      image.DrawLine(bx, by, bx + box_w, by, kBlack);
      image.DrawLine(bx, by + box_h, bx + box_w, by + box_h, kBlack);
      image.DrawLine(bx, by, bx, by + box_h, kBlack);
      image.DrawLine(bx + box_w, by, bx + box_w, by + box_h, kBlack);
      int y = by + pad;
      for (std::size_t s = 0; s < series.size(); ++s) {
        if (series[s].label.empty()) continue;
        image.FillRect(bx + pad, y + text_h / 2 - fs / 2 - 1, swatch, fs + 1, colour(s));
        DrawText(image, bx + 2 * pad + swatch, y, series[s].label, kBlack, fs);
        y += row_h;
      }
    }
  }
  return image;
}

Status WritePlotPng(const std::string& path, const std::vector<PlotSeries>& series,
                    const PlotOptions& options) {
  Result<RgbImage> image = RenderPlot(series, options);
  if (!image.ok()) {
    Error e = image.error();
    e.file = path;
    return e;
  }
  return WritePng(path, image.value());
}

}  // namespace amloc
