// The scan information read from the map: along a straight corridor a scan
// pins the position across it and the heading but says nothing along it; in
// open space out of sonar range it says nothing; it is symmetric positive
// semi-definite everywhere; the step information of M is bounded by 8 and
// grows with the step; and with it the mixture's E_a[H] keeps the position
// along a corridor open where the fixed information pins it, and counts an end
// wall that only part of a component's spread can see.
#include "engine/nav/scan_information.h"

#include <Eigen/Eigenvalues>
#include <catch2/catch.hpp>
#include <cmath>
#include <memory>

#include "engine/nav/scan_entropy.h"
#include "tests/nav/nav_test_world.h"
#include "tests/support/worlds.h"

namespace amloc {
namespace {

struct World {
  std::shared_ptr<const GridMap> grid_map;
  std::shared_ptr<const SensorModel> model;
};

// Returns `map` on a 0.1 m, 24-heading grid with the B21 ring of 2 m sonars.
World MakeWorld(std::shared_ptr<const OccupancyMap> map) {
  World w;
  w.grid_map = std::make_shared<const GridMap>(test::MakeGridMap(map, 0.1, 24));
  SonarRingSpec sonar;
  sonar.max_range = 2.0;
  w.model = std::make_shared<const SensorModel>(
      BuildSensorModel(*w.grid_map, MakeSonarRing(sonar), BeamModelParams{}));
  return w;
}

// A 19.8 m × 1.6 m corridor along x, closed at both ends (pixels 0.1 m).
World Corridor() {
  return MakeWorld(test::MapFromPixels(200, 18, 0.1, [](int c, int r) {
    return r >= 1 && r <= 16 && c >= 1 && c <= 198 ? '.' : '#';
  }));
}

TEST_CASE("along a straight corridor a scan pins y and theta, not x") {
  const World w = Corridor();
  const MapScanInformation info(*w.model, *w.grid_map);
  for (double theta : {0.0, kPi / 2, kPi}) {
    const Eigen::Matrix3d i = info.AtPose(10.05, 0.85, theta);
    INFO("theta " << theta << "\n" << i);
    // Every beam that reaches a wall reads a wall parallel to x, the ends are
    // out of range: nothing changes with x.
    CHECK(i(0, 0) == 0.0);
    CHECK(i(0, 1) == 0.0);
    CHECK(i(0, 2) == 0.0);
    // Across: the side walls at 0.75 m put the pose within a few cm (the fixed
    // default claims 5 cm, an information of 400 m^-2).
    CHECK(i(1, 1) > 400.0);
    CHECK(i(2, 2) > 0.0);
  }
}

TEST_CASE("out of sonar range of every wall a scan tells nothing") {
  const World w = MakeWorld(test::MapFromPixels(120, 120, 0.1, [](int c, int r) {
    return r >= 1 && r <= 118 && c >= 1 && c <= 118 ? '.' : '#';
  }));
  const MapScanInformation info(*w.model, *w.grid_map);
  CHECK(info.AtPose(6.05, 6.05, 0.3) == Eigen::Matrix3d::Zero());
  // A wall cell or a point off the grid: nothing either.
  CHECK(info.AtPose(0.05, 6.05, 0.0) == Eigen::Matrix3d::Zero());
  CHECK(info.AtPose(-3.0, 6.05, 0.0) == Eigen::Matrix3d::Zero());
  // Near a wall: something.
  CHECK(info.AtPose(1.05, 6.05, 0.0).trace() > 0.0);
}

TEST_CASE("the scan information is symmetric positive semi-definite") {
  const test::NicheWorld w = test::MakeNicheWorld();
  const MapScanInformation info(*w.model, *w.grid_map);
  const GridGeometry& g = w.grid_map->geometry;
  int checked = 0, informative = 0;
  for (int iy = 0; iy < g.ny(); iy += 2) {
    for (int ix = 0; ix < g.nx(); ix += 3) {
      for (int it = 0; it < g.ntheta(); it += 5) {
        if (!w.grid_map->IsFree(ix, iy)) continue;
        const Eigen::Matrix3d i = info.AtCell(it, iy, ix);
        CHECK((i - i.transpose()).norm() == 0.0);
        const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(i);
        CHECK(eigen.eigenvalues().minCoeff() >= -1e-9 * (1 + i.norm()));
        ++checked;
        informative += i.trace() > 0 ? 1 : 0;
      }
    }
  }
  CHECK(checked > 100);
  CHECK(informative == checked);  // the corridor is 2 m wide: a wall is always in reach
}

TEST_CASE("the step information of M is 0 for equal bins, grows with the step, at most 8") {
  const World w = Corridor();
  const MapScanInformation info(*w.model, *w.grid_map);
  const int max_bin = w.model->likelihood.binning().max_bin();
  CHECK(info.StepInformation(5, 5) == 0.0);
  const double one = info.StepInformation(5, 6);
  const double three = info.StepInformation(5, 8);
  CHECK(one > 0.0);
  CHECK(three > one);
  CHECK(info.StepInformation(6, 5) == Approx(one));
  CHECK(info.StepInformation(5, max_bin) <= 8.0);
  CHECK(info.StepInformation(0, max_bin) > three);
  // A one-bin step is worth less than the hit Gaussian's alone would give,
  // (Δd / σ)²: the short, max-range and random shares of M do not move with d.
  const RangeBinning& b = w.model->likelihood.binning();
  const double sigma = w.model->likelihood.params().hit_sigma;
  CHECK(one < std::pow(b.bin_width / sigma, 2));
}

TEST_CASE("with the map's scan information the corridor leaves the position along it open") {
  const World w = Corridor();
  const OccupancyField field(*w.grid_map, OccupancyFieldParams{});
  // One component at (10.05, 0.85), heading 0, 0.5 m along, 0.2 m across, 10 degrees.
  GaussianComponent c;
  c.weight = 1;
  c.mean = Eigen::Vector3d(10.05, 0.85, 0.0);
  c.covariance = Eigen::Vector3d(0.25, 0.04, std::pow(DegreesToRadians(10.0), 2)).asDiagonal();
  ScanEntropyParams params;
  params.scan_information = ScanInformation::kMap;
  const MixtureScanEntropy map({c}, *w.model, *w.grid_map, field, OdometryNoise{}, params);
  params.scan_information = ScanInformation::kFixed;
  const MixtureScanEntropy fixed({c}, *w.model, *w.grid_map, field, OdometryNoise{}, params);
  // A scan where the robot stands: the map's information keeps the 0.5 m along
  // x (ln(0.5·√(2πe)/0.1) ≈ 3.0 nats of it), the fixed one claims 5 cm.
  const double h_map = map.Evaluate(0, 0);
  const double h_fixed = fixed.Evaluate(0, 0);
  INFO("map " << h_map << " fixed " << h_fixed);
  CHECK(h_map > 2.5);
  CHECK(h_map > h_fixed + 1.0);
}

TEST_CASE("the map's information counts the cells a component can take, not its mean alone") {
  const World w = Corridor();
  const OccupancyField field(*w.grid_map, OccupancyFieldParams{});
  // The corridor's east end wall is at x = 19.9; the 2 m sonars (from 0.25 m
  // off the centre) reach it from x > 17.65. A component at x = 17.45 sees
  // nothing along x at its mean, but its +2σ point at 18.45 sees the wall; one
  // at x = 10 sees nothing along x anywhere.
  const auto entropy = [&](double x) {
    GaussianComponent c;
    c.weight = 1;
    c.mean = Eigen::Vector3d(x, 0.85, 0.0);
    c.covariance = Eigen::Vector3d(0.25, 0.01, std::pow(DegreesToRadians(5.0), 2)).asDiagonal();
    ScanEntropyParams params;
    params.scan_information = ScanInformation::kMap;
    return MixtureScanEntropy({c}, *w.model, *w.grid_map, field, OdometryNoise{}, params)
        .Evaluate(0, 0);
  };
  const MapScanInformation info(*w.model, *w.grid_map);
  REQUIRE(info.AtPose(17.45, 0.85, 0.0)(0, 0) == 0.0);
  REQUIRE(info.AtPose(18.45, 0.85, 0.0)(0, 0) > 0.0);
  INFO("x = 10: " << entropy(10.05) << ", x = 17.45: " << entropy(17.45));
  CHECK(entropy(17.45) < entropy(10.05) - 0.1);
}

}  // namespace
}  // namespace amloc
