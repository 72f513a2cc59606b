// EstimatePose: the sub-cell mean of the mode, with headings averaged on the circle.
#include "engine/filter/pose_estimate.h"

#include <catch2/catch.hpp>
#include <cmath>

#include "tests/support/belief_stats.h"
#include "tests/support/grids.h"

namespace amloc {
namespace {

// Returns a belief holding a sampled Gaussian blob about `mean` (grid frame), with
// standard deviations `sigma_xy` metres and `sigma_t` radians, plus `weight`
// times that added onto `into`.
void AddBlob(Belief& into, const Pose2& mean, double sigma_xy, double sigma_t, double weight = 1) {
  const GridGeometry& g = into.geometry();
  for (int it = 0; it < g.ntheta(); ++it) {
    const double dt = WrapAngle(g.BinTheta(it) - mean.theta);
    for (int iy = 0; iy < g.ny(); ++iy) {
      const double dy = g.CellCenterY(iy) - mean.y;
      for (int ix = 0; ix < g.nx(); ++ix) {
        const double dx = g.CellCenterX(ix) - mean.x;
        const double e =
            (dx * dx + dy * dy) / (sigma_xy * sigma_xy) + dt * dt / (sigma_t * sigma_t);
        if (e < 40) into.At(it, iy, ix) += static_cast<float>(weight * std::exp(-0.5 * e));
      }
    }
  }
}

TEST_CASE("EstimatePose recovers the sub-cell mean of a blob") {
  const GridGeometry g = test::MakeGeometry(60, 60, 72, 0.05, -1.0, 2.0);
  const double res = 0.05, tres = g.theta_res();
  const Pose2 mean{g.CellCenterX(30) + 0.3 * res, g.CellCenterY(28) - 0.2 * res,
                   g.BinTheta(20) + 0.3 * tres};
  Belief b(g);
  AddBlob(b, mean, 1.5 * res, 0.8 * tres);
  const double total = test::Mass(b);
  for (std::size_t i = 0; i < g.padded_size(); ++i) b.data()[i] /= static_cast<float>(total);
  const PoseEstimate est = EstimatePose(b);
  CHECK(est.cell_ix == 30);
  CHECK(est.cell_iy == 28);
  CHECK(est.cell_it == 20);
  CHECK(est.pose.x == Approx(mean.x).margin(0.02 * res));
  CHECK(est.pose.y == Approx(mean.y).margin(0.02 * res));
  CHECK(std::fabs(WrapAngle(est.pose.theta - mean.theta)) < 0.02 * tres);
  CHECK(est.mode_mass > 0.99);
  CHECK(std::sqrt(est.covariance(0, 0)) == Approx(1.5 * res).epsilon(0.05));
  CHECK(std::sqrt(est.covariance(1, 1)) == Approx(1.5 * res).epsilon(0.05));
  CHECK(std::sqrt(est.covariance(2, 2)) == Approx(0.8 * tres).epsilon(0.1));
  CHECK(std::fabs(est.covariance(0, 1)) < 1e-3 * res * res);
}

TEST_CASE("EstimatePose: a blob straddling θ = 0 averages across the wrap") {
  const GridGeometry g = test::MakeGeometry(20, 20, 72, 0.05);
  const double tres = g.theta_res();
  // −0.4 bins: the peak is bin 0; −0.6 bins: the peak is bin 71. Either way the
  // mean lies just below 0 (just below 2π), not near π.
  for (const double offset : {-0.4, -0.6, 0.45}) {
    INFO("mean at " << offset << " bins");
    const Pose2 mean{g.CellCenterX(10), g.CellCenterY(10), offset * tres};
    Belief b(g);
    AddBlob(b, mean, 0.05, 0.8 * tres);
    const PoseEstimate est = EstimatePose(b);
    CHECK(est.cell_it == (offset < -0.5 ? 71 : 0));
    CHECK(std::fabs(WrapAngle(est.pose.theta - mean.theta)) < 0.02 * tres);
    CHECK(est.pose.theta >= -kPi);
    CHECK(est.pose.theta < kPi);
    CHECK(std::sqrt(est.covariance(2, 2)) == Approx(0.8 * tres).epsilon(0.1));
  }
}

TEST_CASE("EstimatePose takes the higher of two modes, ignoring the other") {
  const GridGeometry g = test::MakeGeometry(80, 30, 36, 0.05);
  Belief b(g);
  const Pose2 weak{g.CellCenterX(15), g.CellCenterY(15), 1.0};
  const Pose2 strong{g.CellCenterX(60) + 0.01, g.CellCenterY(14), 4.0};
  AddBlob(b, weak, 0.08, 0.15, 0.6);
  AddBlob(b, strong, 0.08, 0.15, 1.0);
  const PoseEstimate est = EstimatePose(b, ModeWindow{0.5, DegreesToRadians(45.0)});
  CHECK(est.pose.x == Approx(strong.x).margin(0.005));
  CHECK(est.pose.y == Approx(strong.y).margin(0.005));
  CHECK(std::fabs(WrapAngle(est.pose.theta - strong.theta)) < 0.02);
  CHECK(est.mode_mass == Approx(test::Mass(b) / 1.6).epsilon(0.02));
}

}  // namespace
}  // namespace amloc
