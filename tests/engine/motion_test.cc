// The motion update (eq. 1): the odometry increment, its discretised plan, and
// what each backend does with it on hand-built grids.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "engine/filter/markov_filter.h"
#include "engine/filter/motion_model.h"
#include "tests/support/backends.h"
#include "tests/support/belief_stats.h"
#include "tests/support/grids.h"

namespace amloc {
namespace {

using test::AllFreeMask;
using test::MakeBackend;
using test::MakeGeometry;
using test::NoTables;

constexpr OdometryNoise kNoNoise{0, 0, 0, 0, 0, 0};

// Returns a belief with all its mass in cell (it, iy, ix).
Belief Delta(const GridGeometry& g, int it, int iy, int ix) {
  Belief b(g);
  b.At(it, iy, ix) = 1.0f;
  return b;
}

// Returns Σ weights and Σ weights·position, Σ weights·position² of a kernel.
struct KernelMoments {
  double sum = 0, mean = 0, var = 0;
};
KernelMoments MomentsOf(const ShiftKernel& k) {
  KernelMoments m;
  double s1 = 0, s2 = 0;
  for (std::size_t j = 0; j < k.weights.size(); ++j) {
    const double pos = k.first + static_cast<int>(j);
    m.sum += k.weights[j];
    s1 += k.weights[j] * pos;
    s2 += k.weights[j] * pos * pos;
  }
  m.mean = s1 / m.sum;
  m.var = s2 / m.sum - m.mean * m.mean;
  return m;
}

// Returns the backend `name` over `g` with every cell free and no range tables.
std::unique_ptr<FilterBackend> MotionBackend(const std::string& name, const GridGeometry& g) {
  return MakeBackend(name, NoTables(g), AllFreeMask(g));
}

TEST_CASE("IncrementBetween decomposes a motion into rotate, translate, rotate") {
  SECTION("straight ahead") {
    const OdometryIncrement inc = IncrementBetween({1, 2, 0}, {3, 2, 0});
    CHECK(inc.rot1 == Approx(0).margin(1e-12));
    CHECK(inc.trans == Approx(2));
    CHECK(inc.rot2 == Approx(0).margin(1e-12));
  }
  SECTION("sideways: turn left, drive, turn back") {
    const OdometryIncrement inc = IncrementBetween({0, 0, 0}, {0, 1, 0});
    CHECK(inc.rot1 == Approx(kPi / 2));
    CHECK(inc.trans == Approx(1));
    CHECK(inc.rot2 == Approx(-kPi / 2));
  }
  SECTION("a turn in place is all rot2, across the ±π seam") {
    const OdometryIncrement inc = IncrementBetween({5, 5, 3.0}, {5, 5, -3.0});
    CHECK(inc.rot1 == 0);
    CHECK(inc.trans == 0);
    CHECK(inc.rot2 == Approx(kTwoPi - 6.0));
  }
  SECTION("random increments recompose to the end pose") {
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> pos(-5, 5), ang(-kPi, kPi);
    for (int i = 0; i < 200; ++i) {
      const Pose2 from{pos(rng), pos(rng), ang(rng)}, to{pos(rng), pos(rng), ang(rng)};
      const OdometryIncrement inc = IncrementBetween(from, to);
      CHECK(inc.trans >= 0);
      CHECK(std::fabs(inc.rot1) <= kPi);
      CHECK(std::fabs(inc.rot2) <= kPi);
      const double heading = from.theta + inc.rot1;
      CHECK(from.x + inc.trans * std::cos(heading) == Approx(to.x).margin(1e-9));
      CHECK(from.y + inc.trans * std::sin(heading) == Approx(to.y).margin(1e-9));
      CHECK(std::fabs(WrapAngle(heading + inc.rot2 - to.theta)) < 1e-9);
    }
  }
}

TEST_CASE("MakeShiftKernel: bilinear split convolved with a sampled Gaussian") {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> shift(-20, 20), sigma(1.0, 6.0);
  for (int i = 0; i < 100; ++i) {
    const double s = shift(rng), sg = sigma(rng);
    const ShiftKernel k = MakeShiftKernel(s, sg);
    const KernelMoments m = MomentsOf(k);
    INFO("shift " << s << " sigma " << sg);
    CHECK(m.sum == Approx(1).epsilon(1e-6));
    for (float w : k.weights) CHECK(w >= 0);
    CHECK(m.mean == Approx(s).margin(1e-4));
    // Variance: the Gaussian's (less the tails beyond 3σ) plus the split's frac·(1 − frac).
    const double frac = s - std::floor(s);
    CHECK(m.var == Approx(sg * sg + frac * (1 - frac)).epsilon(0.04));
  }
  SECTION("no blur: a whole shift is one tap, a sub-cell shift two") {
    const ShiftKernel whole = MakeShiftKernel(-3, 0);
    REQUIRE(whole.weights.size() == 1);
    CHECK(whole.first == -3);
    CHECK(whole.weights[0] == 1.0f);
    const ShiftKernel split = MakeShiftKernel(2.25, 0);
    REQUIRE(split.weights.size() == 2);
    CHECK(split.first == 2);
    CHECK(split.weights[0] == Approx(0.75));
    CHECK(split.weights[1] == Approx(0.25));
    const ShiftKernel negative = MakeShiftKernel(-0.3, 0);
    REQUIRE(negative.weights.size() == 2);
    CHECK(negative.first == -1);
    CHECK(negative.weights[0] == Approx(0.3));
    CHECK(negative.weights[1] == Approx(0.7));
  }
}

TEST_CASE("PlanMotion: every kernel sums to 1, shifts follow each slice's heading") {
  const GridGeometry g = MakeGeometry(30, 20, 36, 0.1);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> ang(-kPi, kPi), dist(0, 2.0), coef(0, 0.3);
  for (int i = 0; i < 50; ++i) {
    const OdometryIncrement inc{ang(rng), i % 5 == 0 ? 0.0 : dist(rng), ang(rng)};
    OdometryNoise noise;
    if (i % 2 == 1) {
      noise = OdometryNoise{coef(rng), coef(rng), coef(rng), coef(rng), 0.01, 0.005};
    }
    const MotionPlan plan = PlanMotion(inc, noise, g);
    REQUIRE_FALSE(plan.identity);
    REQUIRE(plan.x_kernels.size() == 36);
    REQUIRE(plan.y_kernels.size() == 36);
    for (int it = 0; it < 36; ++it) {
      const KernelMoments mx = MomentsOf(plan.x_kernels[it]);
      const KernelMoments my = MomentsOf(plan.y_kernels[it]);
      CHECK(mx.sum == Approx(1).epsilon(1e-6));
      CHECK(my.sum == Approx(1).epsilon(1e-6));
      const double heading = g.BinTheta(it) + inc.rot1;
      CHECK(mx.mean == Approx(inc.trans * std::cos(heading) / 0.1).margin(1e-3));
      CHECK(my.mean == Approx(inc.trans * std::sin(heading) / 0.1).margin(1e-3));
    }
    const KernelMoments mt = MomentsOf(plan.theta);
    CHECK(mt.sum == Approx(1).epsilon(1e-6));
    CHECK(mt.mean == Approx((inc.rot1 + inc.rot2) / g.theta_res()).margin(1e-3));
  }
  SECTION("no motion is the identity plan") {
    CHECK(PlanMotion(OdometryIncrement{}, OdometryNoise(), g).identity);
  }
}

TEST_CASE("Motion without noise: a delta moves by whole cells along its heading") {
  const std::string name = GENERATE(as<std::string>(), "reference", "cpu1", "cpu2");
  INFO("backend " << name);
  const GridGeometry g = MakeGeometry(40, 36, 16, 0.1);
  auto backend = MotionBackend(name, g);
  for (int it = 0; it < 16; it += 2) {  // every 45°
    for (int cells : {1, 3, 7}) {
      const bool diagonal = it % 4 == 2;
      const double trans = cells * 0.1 * (diagonal ? std::sqrt(2.0) : 1.0);
      const int dx = static_cast<int>(std::lround(trans * std::cos(g.BinTheta(it)) / 0.1));
      const int dy = static_cast<int>(std::lround(trans * std::sin(g.BinTheta(it)) / 0.1));
      INFO("slice " << it << " cells " << cells << " → (" << dx << ", " << dy << ")");
      REQUIRE(std::abs(dx) + std::abs(dy) == (diagonal ? 2 * cells : cells));
      backend->SetBelief(Delta(g, it, 18, 20));
      const UpdateResult r = backend->ApplyMotion(PlanMotion({0, trans, 0}, kNoNoise, g));
      CHECK(r.mass_kept == Approx(1).epsilon(1e-5));
      const Belief& out = backend->GetBelief();
      CHECK(out.At(it, 18 + dy, 20 + dx) == Approx(1).epsilon(1e-5));
      CHECK(test::Mass(out) == Approx(1).epsilon(1e-5));
    }
  }
}

TEST_CASE("Motion without noise: rotate, translate, rotate in the robot's frame") {
  const std::string name = GENERATE(as<std::string>(), "reference", "cpu1", "cpu2");
  INFO("backend " << name);
  const GridGeometry g = MakeGeometry(40, 36, 16, 0.1);
  auto backend = MotionBackend(name, g);
  // The robot turned left by 90° and drove 0.3 m: in odometry (1, 1, 0) → (1, 1.3, π/2).
  const MotionPlan plan = PlanMotion(IncrementBetween({1, 1, 0}, {1, 1.3, kPi / 2}), kNoNoise, g);
  SECTION("facing +x: ends 3 cells up, facing +y") {
    backend->SetBelief(Delta(g, 0, 18, 20));
    backend->ApplyMotion(plan);
    CHECK(backend->GetBelief().At(4, 21, 20) == Approx(1).epsilon(1e-5));
  }
  SECTION("facing +y: ends 3 cells towards −x, facing −x") {
    backend->SetBelief(Delta(g, 4, 18, 20));
    backend->ApplyMotion(plan);
    CHECK(backend->GetBelief().At(8, 18, 17) == Approx(1).epsilon(1e-5));
  }
  SECTION("facing 315°: ends 3 cells along 45°, facing 45°") {
    backend->SetBelief(Delta(g, 14, 18, 20));
    backend->ApplyMotion(PlanMotion({kPi / 2, 0.3 * std::sqrt(2.0), 0}, kNoNoise, g));
    CHECK(backend->GetBelief().At(2, 21, 23) == Approx(1).epsilon(1e-5));
  }
}

TEST_CASE("Motion without noise: a pure rotation by k bins shifts θ by k") {
  const std::string name = GENERATE(as<std::string>(), "reference", "cpu1", "cpu2");
  INFO("backend " << name);
  const GridGeometry g = MakeGeometry(21, 13, 16, 0.1);
  auto backend = MotionBackend(name, g);
  const Belief before = test::RandomBelief(g, AllFreeMask(g), 5);
  for (int k : {1, 3, -2, 7, 9, -8, 15}) {
    INFO("k = " << k);
    const OdometryIncrement inc = IncrementBetween({2, 3, 0.4}, {2, 3, 0.4 + k * g.theta_res()});
    CHECK(inc.trans == 0);
    backend->SetBelief(before);
    const UpdateResult r = backend->ApplyMotion(PlanMotion(inc, kNoNoise, g));
    CHECK(r.mass_kept == Approx(1).epsilon(1e-5));
    const Belief& after = backend->GetBelief();
    double worst = 0;
    for (int it = 0; it < 16; ++it) {
      const int moved = ((it + k) % 16 + 16) % 16;
      for (int iy = 0; iy < 13; ++iy) {
        for (int ix = 0; ix < 21; ++ix) {
          const double was = before.At(it, iy, ix);
          worst = std::max(worst, std::fabs(after.At(moved, iy, ix) - was) / was);
        }
      }
    }
    CHECK(worst < 1e-5);
  }
}

TEST_CASE("Motion without noise: sub-cell shifts split the mass bilinearly") {
  const std::string name = GENERATE(as<std::string>(), "reference", "cpu1", "cpu2");
  INFO("backend " << name);
  const GridGeometry g = MakeGeometry(40, 36, 16, 0.1);
  auto backend = MotionBackend(name, g);
  SECTION("0.3 cells along +x") {
    backend->SetBelief(Delta(g, 0, 18, 20));
    backend->ApplyMotion(PlanMotion({0, 0.03, 0}, kNoNoise, g));
    CHECK(backend->GetBelief().At(0, 18, 20) == Approx(0.7).epsilon(1e-5));
    CHECK(backend->GetBelief().At(0, 18, 21) == Approx(0.3).epsilon(1e-5));
  }
  SECTION("0.3 cells along −x (facing 180°)") {
    backend->SetBelief(Delta(g, 8, 18, 20));
    backend->ApplyMotion(PlanMotion({0, 0.03, 0}, kNoNoise, g));
    CHECK(backend->GetBelief().At(8, 18, 20) == Approx(0.7).epsilon(1e-5));
    CHECK(backend->GetBelief().At(8, 18, 19) == Approx(0.3).epsilon(1e-5));
  }
  SECTION("(0.5, 0.25) cells: four cells share the mass") {
    const double rot1 = std::atan2(0.25, 0.5);
    backend->SetBelief(Delta(g, 0, 18, 20));
    backend->ApplyMotion(PlanMotion({rot1, std::hypot(0.05, 0.025), -rot1}, kNoNoise, g));
    const Belief& b = backend->GetBelief();
    CHECK(b.At(0, 18, 20) == Approx(0.375).epsilon(1e-5));
    CHECK(b.At(0, 18, 21) == Approx(0.375).epsilon(1e-5));
    CHECK(b.At(0, 19, 20) == Approx(0.125).epsilon(1e-5));
    CHECK(b.At(0, 19, 21) == Approx(0.125).epsilon(1e-5));
  }
  SECTION("a quarter-bin turn splits between two slices") {
    backend->SetBelief(Delta(g, 15, 18, 20));
    backend->ApplyMotion(PlanMotion({0, 0, 0.25 * g.theta_res()}, kNoNoise, g));
    CHECK(backend->GetBelief().At(15, 18, 20) == Approx(0.75).epsilon(1e-5));
    CHECK(backend->GetBelief().At(0, 18, 20) == Approx(0.25).epsilon(1e-5));
  }
}

TEST_CASE("Motion with noise: mass is conserved on free cells and spreads as planned") {
  const std::string name = GENERATE(as<std::string>(), "reference", "cpu1", "cpu2");
  INFO("backend " << name);
  const GridGeometry g = MakeGeometry(64, 48, 72, 0.05);
  auto backend = MotionBackend(name, g);
  // 1 m straight ahead with the default noise: σ_trans = 0.1 m, σ_rot1 = σ_rot2 = 0.05 rad,
  // σ_xy = sqrt((0.1² + (1·0.05)²) / 2) = 0.0791 m = 1.581 cells, σ_θ = 0.0707 rad = 0.810 bins.
  const OdometryNoise noise;
  const MotionPlan plan = PlanMotion({0, 1.0, 0}, noise, g);
  const double sigma_xy = std::sqrt(0.5 * (0.01 + 0.0025)) / 0.05;
  const double sigma_t = std::hypot(0.05, 0.05) / g.theta_res();
  backend->SetBelief(Delta(g, 0, 24, 20));
  const UpdateResult r = backend->ApplyMotion(plan);
  CHECK(r.mass_kept == Approx(1).epsilon(1e-5));
  const Belief& b = backend->GetBelief();
  CHECK(test::Mass(b) == Approx(1).epsilon(1e-5));
  const test::Moments m = test::ComputeMoments(b, 0);
  CHECK(m.mean_x == Approx(40).margin(1e-3));
  CHECK(m.mean_y == Approx(24).margin(1e-3));
  CHECK(m.mean_t == Approx(0).margin(1e-3));
  // The spread is exactly the plan's kernels' …
  CHECK(m.var_x == Approx(MomentsOf(plan.x_kernels[0]).var).epsilon(1e-4));
  CHECK(m.var_y == Approx(MomentsOf(plan.y_kernels[0]).var).epsilon(1e-4));
  CHECK(m.var_t == Approx(MomentsOf(plan.theta).var).epsilon(1e-4));
  // … which are the model's Gaussians sampled at whole cells within 3σ.
  CHECK(m.var_x == Approx(sigma_xy * sigma_xy).epsilon(0.04));
  CHECK(m.var_y == Approx(sigma_xy * sigma_xy).epsilon(0.04));
  CHECK(m.var_t == Approx(sigma_t * sigma_t).epsilon(0.04));
}

TEST_CASE("Motion removes mass that lands on occupied cells or off the grid") {
  const std::string name = GENERATE(as<std::string>(), "reference", "cpu1", "cpu2");
  INFO("backend " << name);
  // nx = 20: rows are padded to 32 floats, so shifts of more than 12 cells exceed the padding.
  const GridGeometry g = MakeGeometry(20, 12, 8, 0.1);
  const auto mask = test::RandomMask(g, 0.75, 17);
  auto backend = MakeBackend(name, NoTables(g), mask);
  std::mt19937 rng(19);
  std::uniform_int_distribution<int> slice(0, 7), row(0, 11), col(0, 19);
  struct Shift {
    int slice, cells;  // slice 0: +x, 2: +y, 4: −x, 6: −y
  };
  for (const Shift s : {Shift{0, 2}, Shift{4, 3}, Shift{0, 14}, Shift{4, 14}, Shift{2, 5},
                        Shift{6, 4}, Shift{0, 19}, Shift{4, 1}, Shift{0, 25}}) {
    for (int trial = 0; trial < 10; ++trial) {
      INFO("shift " << s.cells << " cells along slice " << s.slice << ", trial " << trial);
      const int dx = s.slice == 0 ? s.cells : s.slice == 4 ? -s.cells : 0;
      const int dy = s.slice == 2 ? s.cells : s.slice == 6 ? -s.cells : 0;
      // Six deltas of random mass on free cells of the moving slice.
      Belief before(g);
      double total = 0;
      for (int d = 0; d < 6; ++d) {
        int iy, ix;
        do {
          iy = row(rng);
          ix = col(rng);
        } while (mask[iy * g.row_stride() + ix] == 0);
        before.At(s.slice, iy, ix) += 0.1f + d;
        total += 0.1f + d;
      }
      for (int iy = 0; iy < 12; ++iy) {
        for (int ix = 0; ix < 20; ++ix) before.At(s.slice, iy, ix) /= static_cast<float>(total);
      }
      Belief expected(g);
      double kept = 0;
      for (int iy = 0; iy < 12; ++iy) {
        for (int ix = 0; ix < 20; ++ix) {
          const float v = before.At(s.slice, iy, ix);
          const int tx = ix + dx, ty = iy + dy;
          if (v == 0 || tx < 0 || tx >= 20 || ty < 0 || ty >= 12) continue;
          if (mask[ty * g.row_stride() + tx] == 0) continue;
          expected.At(s.slice, ty, tx) += v;
          kept += v;
        }
      }
      backend->SetBelief(before);
      const UpdateResult r = backend->ApplyMotion(PlanMotion({0, s.cells * 0.1, 0}, kNoNoise, g));
      const Belief& after = backend->GetBelief();
      if (kept == 0) {
        // Nothing survives — up to the ~1e-15 tap that cos(π)·1.4 / 0.1 =
        // −14.000000000000002 leaves on the neighbouring cell.
        CHECK(r.mass_kept < 1e-6);
        continue;
      }
      CHECK(r.mass_kept == Approx(kept).epsilon(1e-5));
      for (int iy = 0; iy < 12; ++iy) {
        for (int ix = 0; ix < 20; ++ix) expected.At(s.slice, iy, ix) /= static_cast<float>(kept);
      }
      CHECK(test::MaxRelativeDifference(expected, after) < 1e-5);
      // Nothing is left in the row padding either.
      for (int it = 0; it < 8; ++it) {
        for (int iy = 0; iy < 12; ++iy) {
          for (std::size_t ix = 20; ix < g.row_stride(); ++ix) CHECK(after.Row(it, iy)[ix] == 0);
        }
      }
    }
  }
}

TEST_CASE("MarkovFilter::Predict resets to uniform when the motion kills the belief") {
  const GridGeometry g = MakeGeometry(20, 12, 8, 0.1);
  auto grid_map = std::make_shared<GridMap>();
  grid_map->geometry = g;
  grid_map->free = AllFreeMask(g);
  grid_map->free_cells = 20 * 12;
  auto model = std::make_shared<SensorModel>(
      SensorModel{SensorRig{}, NoTables(g), LikelihoodTable(RangeBinning{}, BeamModelParams{})});
  MarkovFilter filter(grid_map, model, MakeBackend("cpu1", model->tables, grid_map->free),
                      kNoNoise);
  CHECK(filter.Entropy() == Approx(std::log(20.0 * 12 * 8)));
  filter.SetBelief(Delta(g, 0, 5, 18));
  CHECK(filter.Predict({0, 0.1, 0}) == Approx(1).epsilon(1e-5));
  CHECK(filter.belief().At(0, 5, 19) == Approx(1).epsilon(1e-5));
  CHECK(filter.resets() == 0);
  CHECK(filter.Predict({0, 0.5, 0}) == 0);  // off the +x edge
  CHECK(filter.resets() == 1);
  CHECK(filter.Entropy() == Approx(std::log(20.0 * 12 * 8)));
  CHECK(filter.Predict({}) == 1);  // no motion: nothing happens
}

}  // namespace
}  // namespace amloc
