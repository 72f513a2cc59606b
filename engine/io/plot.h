// Line plots of experiment results, drawn with cairo in DejaVu Sans: x/y series
// with an optional ±band (e.g. one standard deviation), ticks with their labels,
// title, axis labels, linear or log axes, and a legend beside the plot so it
// never covers the data.
#ifndef AMLOC_ENGINE_IO_PLOT_H_
#define AMLOC_ENGINE_IO_PLOT_H_

#include <optional>
#include <string>
#include <vector>

#include "engine/common/status.h"
#include "engine/io/figure.h"
#include "engine/io/png_image.h"

namespace amloc {

struct PlotSeries {
  std::string label;         // legend entry; empty = not in the legend
  std::vector<double> x, y;  // same length; non-finite points (or ≤ 0 on a log axis) are skipped
  std::vector<double> band;  // empty, or one half-width per point: shades y ± band
  std::optional<Rgb> color;  // default: the palette colour of the series' index
  bool dashed = false;       // a guide (e.g. a slope) rather than data: dashed, no markers
};

struct PlotOptions {
  std::string title, x_label, y_label;
  bool log_x = false, log_y = false;
  int width = 800, height = 500;
  bool legend = true;
  // What the shaded bands are, written under the legend (e.g. "shaded: ± 1 std").
  std::string band_note;
};

// Returns the plot of `series` as a figure. Errors: no plottable point, series
// whose x, y (and band) lengths differ, an image too small for its margins.
Result<Figure> RenderPlot(const std::vector<PlotSeries>& series, const PlotOptions& options);

// Renders the plot and writes it to `path` in `format` (atomically).
Status WritePlot(const std::string& path, const std::vector<PlotSeries>& series,
                 const PlotOptions& options, FigureFormat format);

}  // namespace amloc

#endif  // AMLOC_ENGINE_IO_PLOT_H_
