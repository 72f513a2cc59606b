#include "engine/control/clearance_map.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace amloc {
namespace {

// One-dimensional squared distance transform of `f` (n samples) into `d`.
void DistanceTransform1d(const std::vector<double>& f, int n, std::vector<double>& d,
                         std::vector<int>& v, std::vector<double>& z) {
  const double inf = std::numeric_limits<double>::infinity();
  int k = 0;
  v[0] = 0;
  z[0] = -inf;
  z[1] = inf;
  for (int q = 1; q < n; ++q) {
    if (f[q] == inf) continue;
    while (true) {
      if (f[v[k]] == inf) {  // only possible for the first parabola
        v[k] = q;
        z[k] = -inf;
        z[k + 1] = inf;
        break;
      }
      const double s =
          ((f[q] + q * static_cast<double>(q)) - (f[v[k]] + v[k] * static_cast<double>(v[k]))) /
          (2.0 * (q - v[k]));
      if (s <= z[k]) {
        if (k == 0) {
          v[0] = q;
          z[0] = -inf;
          z[1] = inf;
          break;
        }
        --k;
        continue;
      }
      ++k;
      v[k] = q;
      z[k] = s;
      z[k + 1] = inf;
      break;
    }
  }
  k = 0;
  for (int q = 0; q < n; ++q) {
    while (z[k + 1] < q) ++k;
    const double diff = q - v[k];
    d[q] = f[v[k]] == inf ? inf : diff * diff + f[v[k]];
  }
}

}  // namespace

ClearanceMap::ClearanceMap(std::shared_ptr<const OccupancyMap> map) : map_(std::move(map)) {
  // The transform runs in distance_ itself, row by row, so it needs no copy of the
  // map and never walks a column through memory (both matter for 10^8 pixels).
  const int w = map_->width, h = map_->height;
  distance_.assign(static_cast<std::size_t>(w) * h, 0.0f);
  const auto blocked = [&](int col, int row) {
    return map_->cells[static_cast<std::size_t>(row) * w + col] != CellState::kFree;
  };
  // Pass 1, down then up the columns: the distance in pixels to the nearest blocked
  // pixel of the same column, the rows just outside the map counting as blocked
  // (whole numbers up to h, exact in a float).
  for (int row = 0; row < h; ++row) {
    float* out = distance_.data() + static_cast<std::size_t>(row) * w;
    for (int col = 0; col < w; ++col) {
      out[col] = blocked(col, row) ? 0.0f : (row > 0 ? out[col - w] + 1.0f : 1.0f);
    }
  }
  for (int row = h - 1; row >= 0; --row) {
    float* out = distance_.data() + static_cast<std::size_t>(row) * w;
    for (int col = 0; col < w; ++col) {
      out[col] = std::min(out[col], row + 1 < h ? out[col + w] + 1.0f : 1.0f);
    }
  }
  // Pass 2, along each row: the 1-D transform of the squared column distances, with
  // a blocked column just outside the map on either side.
  std::vector<double> f(w + 2), d(w + 2), z(w + 3);
  std::vector<int> v(w + 2);
  for (int row = 0; row < h; ++row) {
    float* out = distance_.data() + static_cast<std::size_t>(row) * w;
    f[0] = f[w + 1] = 0;
    for (int col = 0; col < w; ++col) f[col + 1] = static_cast<double>(out[col]) * out[col];
    DistanceTransform1d(f, w + 2, d, v, z);
    for (int col = 0; col < w; ++col) {
      out[col] = static_cast<float>(std::sqrt(d[col + 1]) * map_->resolution);
    }
  }
}

Pose2 ClearanceMap::WorldToMap(const Pose2& world) const {
  const double c = std::cos(map_->origin_yaw), s = std::sin(map_->origin_yaw);
  const double dx = world.x - map_->origin_x, dy = world.y - map_->origin_y;
  return {c * dx + s * dy, -s * dx + c * dy, WrapAngle(world.theta - map_->origin_yaw)};
}

Pose2 ClearanceMap::MapToWorld(const Pose2& p) const {
  const double c = std::cos(map_->origin_yaw), s = std::sin(map_->origin_yaw);
  return {map_->origin_x + c * p.x - s * p.y, map_->origin_y + s * p.x + c * p.y,
          WrapAngle(p.theta + map_->origin_yaw)};
}

double ClearanceMap::At(double x, double y) const {
  const Pose2 p = WorldToMap(Pose2{x, y, 0});
  const double res = map_->resolution;
  const int col = static_cast<int>(std::floor(p.x / res));
  const int row = static_cast<int>(std::floor(p.y / res));
  if (map_->At(col, row) != CellState::kFree) return 0.0;
  const double centre_dist = distance_[static_cast<std::size_t>(row) * map_->width + col];
  const double offset = std::hypot(p.x - (col + 0.5) * res, p.y - (row + 0.5) * res);
  // Any point of a blocked pixel B is at least |P − centre(B)| − res/√2 from P, and
  // |P − centre(B)| ≥ centre_dist − offset: a lower bound on the true clearance.
  return std::max(0.0, centre_dist - res * 0.7071067811865476 - offset);
}

bool ClearanceMap::Fits(double x, double y, double radius) const {
  return At(x, y) >= radius || !NearestObstacle(x, y, radius);
}

std::optional<Pose2> ClearanceMap::NearestObstacle(double x, double y, double reach) const {
  const Pose2 p = WorldToMap(Pose2{x, y, 0});
  const double res = map_->resolution;
  const int col0 = static_cast<int>(std::floor((p.x - reach) / res));
  const int col1 = static_cast<int>(std::floor((p.x + reach) / res));
  const int row0 = static_cast<int>(std::floor((p.y - reach) / res));
  const int row1 = static_cast<int>(std::floor((p.y + reach) / res));
  std::optional<Pose2> nearest;
  double best = reach * reach;
  for (int row = row0; row <= row1; ++row) {
    const double py = std::clamp(p.y, row * res, (row + 1) * res);
    for (int col = col0; col <= col1; ++col) {
      if (map_->At(col, row) == CellState::kFree) continue;
      const double px = std::clamp(p.x, col * res, (col + 1) * res);
      const double d2 = (px - p.x) * (px - p.x) + (py - p.y) * (py - p.y);
      if (d2 < best) {
        best = d2;
        nearest = MapToWorld(Pose2{px, py, 0});
      }
    }
  }
  return nearest;
}

std::optional<Pose2> ClearanceMap::NearestRoom(double x, double y, double radius) const {
  const Pose2 p = WorldToMap(Pose2{x, y, 0});
  const double res = map_->resolution;
  std::optional<Pose2> nearest;
  double best = std::numeric_limits<double>::infinity();
  for (int row = 0; row < map_->height; ++row) {
    const double cy = (row + 0.5) * res;
    for (int col = 0; col < map_->width; ++col) {
      if (map_->At(col, row) != CellState::kFree) continue;
      // At() of a pixel centre: the centre distance less half a pixel diagonal.
      const double room =
          distance_[static_cast<std::size_t>(row) * map_->width + col] - res * 0.7071067811865476;
      if (room < radius) continue;
      const double cx = (col + 0.5) * res;
      const double d2 = (cx - p.x) * (cx - p.x) + (cy - p.y) * (cy - p.y);
      if (d2 < best) {
        best = d2;
        nearest = MapToWorld(Pose2{cx, cy, 0});
      }
    }
  }
  return nearest;
}

}  // namespace amloc
