#include "engine/io/belief_picture.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

namespace amloc {

namespace {

// Draws a pose marker: a ring and a tick from the centre along the heading.
void DrawPose(RgbImage& image, const GridGeometry& g, int scale, const Pose2& pose, Rgb color) {
  const double px = (pose.x - g.origin_x()) / g.xy_res() * scale;
  const double py = (g.ny() - (pose.y - g.origin_y()) / g.xy_res()) * scale;
  const int radius = std::max(6, scale * 3 / 2);
  const int thickness = std::max(2, radius / 4);
  const int cx = static_cast<int>(std::lround(px)), cy = static_cast<int>(std::lround(py));
  image.DrawCircle(cx, cy, radius, color, thickness);
  const double len = 2.0 * radius;  // image y points down, so the heading's sin flips
  image.DrawLine(cx, cy, static_cast<int>(std::lround(px + len * std::cos(pose.theta))),
                 static_cast<int>(std::lround(py - len * std::sin(pose.theta))), color, thickness);
}

}  // namespace

Result<RgbImage> RenderBeliefPicture(const Belief& belief, const GridMap& map,
                                     const BeliefPictureOptions& options) {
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

  RgbImage image(nx * scale, ny * scale, kWhite);
  for (int iy = 0; iy < ny; ++iy) {
    for (int ix = 0; ix < nx; ++ix) {
      Rgb c = kPictureObstacle;
      if (map.IsFree(ix, iy)) {
        const double v = marginal[static_cast<std::size_t>(iy) * nx + ix];
        double dark = 0;
        if (peak > 0 && v > 0)
          dark = std::clamp(1.0 + std::log10(v / peak) / options.decades, 0.0, 1.0);
        const auto level = static_cast<std::uint8_t>(std::lround(255.0 * (1.0 - dark)));
        c = {level, level, level};
      }
      image.FillRect(ix * scale, (ny - 1 - iy) * scale, scale, scale, c);
    }
  }
  if (options.estimate) DrawPose(image, g, scale, *options.estimate, kPictureEstimate);
  if (options.truth) DrawPose(image, g, scale, *options.truth, kPictureTruth);
  return image;
}

}  // namespace amloc
