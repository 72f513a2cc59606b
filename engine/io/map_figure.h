// A figure of a grid map in world metres, the frame that belief pictures and
// navigation paths share: the map's cells (one colour each) inside a frame with
// ticks in metres (the map's world frame), a caption and a legend above, a
// scale bar, and room on the right for a colorbar.
#ifndef AMLOC_ENGINE_IO_MAP_FIGURE_H_
#define AMLOC_ENGINE_IO_MAP_FIGURE_H_

#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "engine/common/pose.h"
#include "engine/io/cairo_canvas.h"
#include "engine/io/figure.h"
#include "engine/io/png_image.h"
#include "engine/map/grid_map.h"

namespace amloc {

// Where the grid lies in a map figure: the map area's top-left pixel, the pixels
// per cell and the number of rows (the top image row shows the highest y).
struct MapLayout {
  int left = 0, top = 0, scale = 1, ny = 0;
  // Returns the pixel (column, row) of the centre of cell (ix, iy).
  void CellCentre(int ix, int iy, int* px, int* py) const {
    *px = left + ix * scale + scale / 2;
    *py = top + (ny - 1 - iy) * scale + scale / 2;
  }
};

// How a legend entry is drawn.
enum class LegendMark { kPose, kLine };

class MapFigure {
 public:
  // A figure of `map` with `cells` (nx × ny pixels, one per cell, top row the
  // highest y) drawn `scale` pixels to a cell as its map area, `caption` above it, and a colorbar's
  // room when `colorbar_label` is not empty.
  MapFigure(const GridMap& map, int scale, const RgbImage& cells, const std::string& caption,
            const std::string& colorbar_label);

  CairoCanvas& canvas() { return *canvas_; }
  const MapLayout& layout() const { return layout_; }
  // Returns the pixel of grid-frame point (x, y), metres.
  double PixelX(double x) const;
  double PixelY(double y) const;
  // Strokes a pose marker at grid-frame `pose`: a ring and a heading tick.
  void DrawPose(const Pose2& pose, Rgb c);
  // Adds an entry to the legend above the map, right-aligned.
  void AddLegend(const std::string& name, Rgb c, LegendMark mark);
  // Draws the colorbar: the ramp (colormap.h) from 10^low (bottom) to 10^high
  // (top), ticked at whole decades.
  void DrawLogColorbar(double low, double high);
  // Draws the colorbar: the ramp from `low` (bottom) to `high` (top), ticked at
  // round values.
  void DrawLinearColorbar(double low, double high);
  // Names the axes (default "x (m)" and "y (m)", in the map's world frame).
  void SetAxisLabels(const std::string& x_label, const std::string& y_label);
  // Draws the scale bar and the legend; returns the figure.
  Figure Finish();

 private:
  // Draws the ramp, its frame, `ticks` (value, label) on the scale low … high
  // (bottom … top) and the colorbar's label.
  void DrawColorbar(double low, double high,
                    const std::vector<std::pair<double, std::string>>& ticks);

  const GridMap& map_;
  MapLayout layout_;
  int width_ = 0, height_ = 0, right_ = 0;
  std::string colorbar_label_;
  std::string x_label_ = "x (m)", y_label_ = "y (m)";
  std::vector<std::pair<std::string, std::pair<Rgb, LegendMark>>> legend_;
  std::unique_ptr<CairoCanvas> canvas_;
};

// Strokes a pose marker of `radius` pixels at pixel (cx, cy) with `heading` (rad).
void StrokePose(CairoCanvas& canvas, double cx, double cy, double radius, double heading, Rgb c);

}  // namespace amloc

#endif  // AMLOC_ENGINE_IO_MAP_FIGURE_H_
