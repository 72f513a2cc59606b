#include "engine/io/belief_picture.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "engine/io/colormap.h"
#include "engine/io/map_figure.h"

namespace amloc {

Result<Figure> RenderBeliefPicture(const Belief& belief, const GridMap& map,
                                   const BeliefPictureOptions& options, MapLayout* layout_out) {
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
  RgbImage cells(nx, ny, kWhite);
  for (int iy = 0; iy < ny; ++iy) {
    for (int ix = 0; ix < nx; ++ix) {
      Rgb c = kPictureObstacle;
      if (map.IsFree(ix, iy)) {
        const double v = marginal[static_cast<std::size_t>(iy) * nx + ix];
        const double t = peak > 0 && v > 0 ? 1.0 + std::log10(v / peak) / options.decades : -1;
        c = t > 0 ? RampColor(t) : kWhite;
      }
      cells.SetPixel(ix, ny - 1 - iy, c);
    }
  }

  const std::string bar_label = options.reduction == ThetaReduction::kSum
                                    ? "P(x, y) per cell, summed over θ"
                                    : "P(x, y, θ) per cell, max over θ";
  MapFigure figure(map, scale, cells, options.caption, bar_label);
  if (options.estimate) {
    figure.DrawPose(*options.estimate, kPictureEstimate);
    figure.AddLegend("estimate", kPictureEstimate, LegendMark::kPose);
  }
  if (options.truth) {
    figure.DrawPose(*options.truth, kPictureTruth);
    figure.AddLegend("truth", kPictureTruth, LegendMark::kPose);
  }
  if (peak > 0) {
    figure.DrawLogColorbar(std::log10(peak) - options.decades, std::log10(peak));
  } else {
    figure.DrawLogColorbar(0, 0);
  }
  if (layout_out != nullptr) *layout_out = figure.layout();
  return figure.Finish();
}

}  // namespace amloc
