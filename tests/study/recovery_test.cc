// Recovery by uniform mixing (`--recovery ε`): the mixed values on a small
// analytic case, the CPU backend against the host default (the reference
// backend), and the CPU backend's row spans after mixing (every free row holds
// mass, so later updates that skip empty rows still agree with the reference).
#include <catch2/catch.hpp>
#include <cmath>
#include <vector>

#include "engine/backend/cpu_backend.h"
#include "engine/backend/reference_backend.h"
#include "engine/filter/motion_model.h"
#include "engine/sensor/beam_model.h"
#include "tests/support/backends.h"
#include "tests/support/belief_stats.h"
#include "tests/support/grids.h"

namespace amloc {
namespace {

// Checks the two beliefs agree cell by cell to float rounding.
void CheckSame(FilterBackend& a, FilterBackend& b) {
  CHECK(test::MaxRelativeDifference(a.GetBelief(), b.GetBelief()) < 1e-5);
}

TEST_CASE("MixUniform: (1 - eps) Bel + eps U over the free cells, on every backend") {
  const GridGeometry g = test::MakeGeometry(20, 12, 8);
  const AlignedBuffer<std::uint8_t> mask = test::RandomMask(g, 0.6, 5);
  std::size_t free_xy = 0;
  for (int iy = 0; iy < g.ny(); ++iy) {
    for (int ix = 0; ix < g.nx(); ++ix) free_xy += mask[iy * g.row_stride() + ix];
  }
  REQUIRE(free_xy > 10);
  // All mass on one free cell: after mixing it holds (1 - eps) + eps/n, every
  // other free cell eps/n, every occupied cell 0.
  int px = -1, py = -1;
  for (int iy = 0; iy < g.ny() && px < 0; ++iy) {
    for (int ix = 0; ix < g.nx(); ++ix) {
      if (mask[iy * g.row_stride() + ix] && iy > 3) {
        px = ix, py = iy;
        break;
      }
    }
  }
  REQUIRE(px >= 0);
  Belief peak(g);
  peak.At(3, py, px) = 1.0f;
  const double eps = 0.1;
  const double share = eps / (static_cast<double>(free_xy) * g.ntheta());
  for (const char* name : {"reference", "cpu1", "cpu2"}) {
    INFO(name);
    auto backend = test::MakeBackend(name, test::NoTables(g), mask);
    backend->SetBelief(peak);
    CHECK(backend->MixUniform(eps) == Approx(1.0).epsilon(1e-6));
    const Belief& b = backend->GetBelief();
    CHECK(test::Mass(b) == Approx(1.0).epsilon(1e-6));
    CHECK(b.At(3, py, px) == Approx(1 - eps + share).epsilon(1e-5));
    int wrong = 0;
    for (int it = 0; it < g.ntheta(); ++it) {
      for (int iy = 0; iy < g.ny(); ++iy) {
        for (int ix = 0; ix < g.nx(); ++ix) {
          if (it == 3 && iy == py && ix == px) continue;
          const double expected = mask[iy * g.row_stride() + ix] ? share : 0.0;
          wrong += std::fabs(b.At(it, iy, ix) - expected) > 1e-5 * share;
        }
      }
    }
    CHECK(wrong == 0);
    // ε = 0 changes nothing.
    backend->SetBelief(peak);
    backend->MixUniform(0.0);
    CHECK(backend->GetBelief().At(3, py, px) == 1.0f);
  }
}

TEST_CASE("MixUniform on the CPU backend keeps its row spans right for later updates") {
  const GridGeometry g = test::MakeGeometry(48, 40, 36);
  const AlignedBuffer<std::uint8_t> mask = test::RandomMask(g, 0.8, 9);
  const RangeBinning binning{0.1, 4.0};
  auto tables = test::RandomTables(g, mask, binning, 2, 6, 17);
  ReferenceBackend reference(tables, mask);
  CpuBackend cpu(tables, mask, 2);
  // A belief on a few rows of one slice: the CPU backend's spans are narrow.
  Belief narrow(g);
  for (int ix = 0; ix < g.nx(); ++ix) {
    if (mask[20 * g.row_stride() + ix]) narrow.At(5, 20, ix) = 1.0f;
  }
  reference.SetBelief(narrow);
  cpu.SetBelief(narrow);
  reference.Normalize();
  cpu.Normalize();
  const LikelihoodTable likelihood(binning, BeamModelParams());
  for (int round = 0; round < 3; ++round) {
    INFO("round " << round);
    reference.MixUniform(0.05);
    cpu.MixUniform(0.05);
    CheckSame(reference, cpu);
    // Every free row of every slice holds mass.
    const Belief& b = cpu.GetBelief();
    int empty_free_rows = 0;
    for (int it = 0; it < g.ntheta(); ++it) {
      for (int iy = 0; iy < g.ny(); ++iy) {
        bool any_free = false, any_mass = false;
        for (int ix = 0; ix < g.nx(); ++ix) {
          any_free |= mask[iy * g.row_stride() + ix] != 0;
          any_mass |= b.At(it, iy, ix) > 0;
        }
        empty_free_rows += any_free && !any_mass;
      }
    }
    CHECK(empty_free_rows == 0);
    // A motion and a sensor update after mixing agree with the reference: rows
    // outside a stale span would have been skipped.
    const MotionPlan plan = PlanMotion({0.3, 0.4, -0.2}, OdometryNoise(), g);
    reference.ApplyMotion(plan);
    cpu.ApplyMotion(plan);
    CheckSame(reference, cpu);
    const std::vector<BeamLikelihood> beams{BeamLikelihood{0, 3, likelihood.LogRow(10 + round)},
                                            BeamLikelihood{1, 11, likelihood.LogRow(25)}};
    reference.ApplyBeams(beams);
    cpu.ApplyBeams(beams);
    CheckSame(reference, cpu);
    CHECK(cpu.Entropy() == Approx(reference.Entropy()).epsilon(1e-5));
  }
}

}  // namespace
}  // namespace amloc
