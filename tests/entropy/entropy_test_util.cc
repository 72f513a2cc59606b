#include "tests/entropy/entropy_test_util.h"

#include <catch2/catch.hpp>
#include <cmath>
#include <random>
#include <string>

#include "engine/sensor/sensor_rig.h"
#include "tests/support/worlds.h"

namespace amloc::test {

std::shared_ptr<const GridMap> SmallRoom(double xy_res, int ntheta) {
  const auto map = MapFromPixels(60, 40, 0.05, [](int c, int r) {
    char v = '.';
    if (r < 1 || r >= 39 || c < 1 || c >= 59) v = '#';
    if (c >= 12 && c < 20 && r >= 8 && r < 16) v = '#';                  // box
    if (c >= 38 && c < 40 && r >= 18 + (c - 38) * 6 && r < 32) v = '#';  // slanted wall
    if (c >= 45 && c < 50 && r >= 5 && r < 9) v = '?';                   // unknown patch
    return v;
  });
  return std::make_shared<GridMap>(MakeGridMap(map, xy_res, ntheta));
}

std::shared_ptr<const SensorModel> SonarModel(const GridMap& grid_map) {
  return std::make_shared<SensorModel>(
      BuildSensorModel(grid_map, MakeSonarRing(SonarRingSpec()), BeamModelParams()));
}

std::shared_ptr<const SensorModel> LaserModel(const GridMap& grid_map) {
  LaserRecord scan;
  scan.start_angle = -kPi / 2;
  scan.angular_resolution = kPi / 180;
  scan.ranges.assign(180, 1.0);
  LaserSpec spec;
  spec.beams = 24;
  spec.max_range = 8.0;
  Result<SensorRig> rig = LaserRigFromRecord(scan, spec);
  REQUIRE(rig.ok());
  return std::make_shared<SensorModel>(BuildSensorModel(grid_map, rig.value(), BeamModelParams()));
}

namespace {

// Divides every cell by the belief's total mass (in double).
void NormalizeInPlace(Belief& b) {
  const GridGeometry& g = b.geometry();
  double total = 0;
  for (int it = 0; it < g.ntheta(); ++it) {
    for (int iy = 0; iy < g.ny(); ++iy) {
      for (int ix = 0; ix < g.nx(); ++ix) total += b.At(it, iy, ix);
    }
  }
  REQUIRE(total > 0);
  for (int it = 0; it < g.ntheta(); ++it) {
    for (int iy = 0; iy < g.ny(); ++iy) {
      for (int ix = 0; ix < g.nx(); ++ix) {
        b.At(it, iy, ix) = static_cast<float>(b.At(it, iy, ix) / total);
      }
    }
  }
}

}  // namespace

Belief SparseBelief(const GridMap& grid_map, double fraction, bool empty_slices,
                    std::uint32_t seed) {
  const GridGeometry& g = grid_map.geometry;
  std::mt19937 rng(seed);
  std::bernoulli_distribution keep(fraction);
  std::uniform_real_distribution<float> value(0.01f, 1.0f);
  Belief b(g);
  for (int it = 0; it < g.ntheta(); ++it) {
    if (empty_slices && it % 3 == 1) continue;
    for (int iy = 0; iy < g.ny(); ++iy) {
      for (int ix = 0; ix < g.nx(); ++ix) {
        if (grid_map.IsFree(ix, iy) && keep(rng)) b.At(it, iy, ix) = value(rng);
      }
    }
  }
  NormalizeInPlace(b);
  return b;
}

Belief BlobBelief(const GridMap& grid_map, const std::vector<Blob>& blobs) {
  const GridGeometry& g = grid_map.geometry;
  std::vector<double> density(g.padded_size(), 0.0);
  for (const Blob& blob : blobs) {
    std::vector<double> own(g.padded_size(), 0.0);
    double own_total = 0;
    for (int it = 0; it < g.ntheta(); ++it) {
      const double dt = WrapAngle(g.BinTheta(it) - blob.theta) / blob.sigma_theta;
      for (int iy = 0; iy < g.ny(); ++iy) {
        const double dy = (g.CellCenterY(iy) - blob.y) / blob.sigma_xy;
        for (int ix = 0; ix < g.nx(); ++ix) {
          if (!grid_map.IsFree(ix, iy)) continue;
          const double dx = (g.CellCenterX(ix) - blob.x) / blob.sigma_xy;
          const double p = std::exp(-0.5 * (dx * dx + dy * dy + dt * dt));
          own[g.Index(it, iy, ix)] = p;
          own_total += p;
        }
      }
    }
    REQUIRE(own_total > 0);
    for (std::size_t i = 0; i < own.size(); ++i) density[i] += blob.weight * own[i] / own_total;
  }
  Belief b(g);
  for (std::size_t i = 0; i < density.size(); ++i) b.data()[i] = static_cast<float>(density[i]);
  NormalizeInPlace(b);
  return b;
}

Belief Uniform(const GridMap& grid_map) {
  return UniformBelief(grid_map.geometry, grid_map.free.data());
}

}  // namespace amloc::test
