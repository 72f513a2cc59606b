// The CPU backend against the scalar reference backend, on random and on sparse
// beliefs (the CPU backend skips rows outside each slice's span of mass), and the
// CPU backend's determinism across thread counts and runs.
#include <catch2/catch.hpp>
#include <cmath>
#include <cstring>
#include <random>
#include <string>
#include <vector>

#include "engine/backend/cpu_backend.h"
#include "engine/backend/reference_backend.h"
#include "engine/filter/motion_model.h"
#include "engine/sensor/beam_model.h"
#include "tests/support/belief_readers.h"
#include "tests/support/belief_stats.h"
#include "tests/support/grids.h"

namespace amloc {
namespace {

// nx = 37: rows padded to 48 floats, 11 floats of padding.
constexpr int kNx = 37, kNy = 23, kNt = 24;
// Slices for the motion update's chunks of θ: several mix groups per chunk, the
// last group partial (90 = 22 · 4 + 2), and θ shifts that reach past a chunk.
constexpr int kManyNt = 90;

// Hand-built plans whose shifts exceed the row padding both ways, and large turns.
std::vector<MotionPlan> Plans(const GridGeometry& g) {
  std::vector<MotionPlan> plans;
  plans.push_back(PlanMotion({2.0, 1.7, -0.7}, OdometryNoise(), g));    // 17 cells, noisy
  plans.push_back(PlanMotion({-0.4, 0.25, 0.1}, OdometryNoise(), g));   // within the padding
  plans.push_back(PlanMotion({0, 0, -kPi * 0.9}, OdometryNoise(), g));  // a large turn
  MotionPlan wide;
  for (int it = 0; it < g.ntheta(); ++it) {
    const bool even = it % 2 == 0;
    wide.x_kernels.push_back(MakeShiftKernel(even ? 15.3 : -13.6, 0.8));
    wide.y_kernels.push_back(MakeShiftKernel(even ? -7.6 : 9.2, it % 3 == 0 ? 0.0 : 1.1));
  }
  wide.theta = MakeShiftKernel(10.4, 1.3);
  plans.push_back(wide);
  MotionPlan exact = wide;
  for (int it = 0; it < g.ntheta(); ++it) {
    exact.x_kernels[it] = MakeShiftKernel(it % 2 == 0 ? -12 : 13, 0);  // ±(padding + 1, 2)
    exact.y_kernels[it] = MakeShiftKernel(it % 2 == 0 ? 3 : -4, 0);
  }
  exact.theta = MakeShiftKernel(-13, 0);
  plans.push_back(exact);
  return plans;
}

// Returns a belief with mass only in a few rows of a few slices, and in the first
// and last rows.
Belief SparseBelief(const GridGeometry& g, const AlignedBuffer<std::uint8_t>& mask) {
  Belief b(g);
  auto put = [&](int it, int iy, int ix, float v) {
    if (mask[iy * g.row_stride() + ix]) b.At(it, iy, ix) = v;
  };
  for (int iy = 5; iy <= 7; ++iy) {
    for (int ix = 0; ix < g.nx(); ++ix) put(3, iy, ix, 0.5f + 0.01f * ix);
  }
  for (int ix = 10; ix < 14; ++ix) put(17, 12, ix, 2.0f);
  put(20, g.ny() - 1, g.nx() - 1, 1.0f);
  put(0, 0, 0, 1.0f);
  put(0, g.ny() - 1, 5, 0.7f);
  put(9, 0, g.nx() - 2, 0.3f);
  const double total = test::Mass(b);
  for (std::size_t i = 0; i < g.padded_size(); ++i) b.data()[i] /= static_cast<float>(total);
  return b;
}

// The beams of one reading per sensor, readings drawn at random.
std::vector<BeamLikelihood> Beams(const RangeTableSet& tables, const LikelihoodTable& lt, int count,
                                  std::uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_int_distribution<int> reading(0, lt.num_bins() - 1);
  std::vector<BeamLikelihood> beams;
  for (int k = 0; k < count; ++k) {
    beams.push_back({tables.beam_table[k], tables.beam_offset[k], lt.LogRow(reading(rng))});
  }
  return beams;
}

// Checks that both backends hold the same belief and entropy.
void CheckSame(FilterBackend& reference, FilterBackend& cpu) {
  CHECK(test::MaxRelativeDifference(reference.GetBelief(), cpu.GetBelief()) <= 1e-5);
  CHECK(cpu.Entropy() == Approx(reference.Entropy()).epsilon(1e-6));
}

TEST_CASE("CpuBackend agrees with ReferenceBackend") {
  const int nt = GENERATE(kNt, kManyNt);
  const GridGeometry g = test::MakeGeometry(kNx, kNy, nt, 0.1);
  const auto mask = test::RandomMask(g, 0.85, 21);
  const bool wide_bins = GENERATE(false, true);
  const RangeBinning binning = wide_bins ? RangeBinning{0.1, 30.0} : RangeBinning{0.1, 6.5};
  auto tables = test::RandomTables(g, mask, binning, 3, 24, 22);
  REQUIRE(tables->tables[0].wide() == wide_bins);
  const LikelihoodTable lt(binning, BeamModelParams());
  const int sparse = GENERATE(0, 1);
  const Belief start = sparse ? SparseBelief(g, mask) : test::RandomBelief(g, mask, 23);
  INFO((sparse ? "sparse" : "random")
       << " belief, " << binning.num_bins() << " bins, " << nt << " slices");
  ReferenceBackend reference(tables, mask);
  CpuBackend cpu(tables, mask, 2);
  reference.SetBelief(start);
  cpu.SetBelief(start);
  CheckSame(reference, cpu);

  const std::vector<MotionPlan> plans = Plans(g);
  for (std::size_t p = 0; p < plans.size(); ++p) {
    INFO("plan " << p);
    const double kept_ref = reference.ApplyMotion(plans[p]).mass_kept;
    const double kept_cpu = cpu.ApplyMotion(plans[p]).mass_kept;
    CHECK(kept_ref > 0);
    CHECK(kept_cpu == Approx(kept_ref).epsilon(1e-5));
    CheckSame(reference, cpu);
    const int count = p % 2 == 0 ? 24 : 1;
    INFO(count << " beams");
    const std::vector<BeamLikelihood> beams = Beams(*tables, lt, count, 30 + p);
    const double lik_ref = reference.ApplyBeams(beams).mass_kept;
    const double lik_cpu = cpu.ApplyBeams(beams).mass_kept;
    CHECK(lik_ref > 0);
    CHECK(lik_cpu == Approx(lik_ref).epsilon(1e-5));
    CheckSame(reference, cpu);
  }
  SECTION("Normalize returns the mass and rescales to 1") {
    Belief heavy = cpu.GetBelief();
    for (std::size_t i = 0; i < g.padded_size(); ++i) heavy.data()[i] *= 3.0f;
    reference.SetBelief(heavy);
    cpu.SetBelief(heavy);
    CHECK(reference.Normalize() == Approx(3).epsilon(1e-5));
    CHECK(cpu.Normalize() == Approx(3).epsilon(1e-5));
    CHECK(test::Mass(cpu.GetBelief()) == Approx(1).epsilon(1e-6));
    CheckSame(reference, cpu);
  }
}

// The CPU backend leaves a motion's renormalisation to the next sensor update;
// whatever reads the belief in between sees, bit for bit, what it would see had the
// renormalisation been done at once (`looked`: GetBelief after each motion).
TEST_CASE("CpuBackend: a motion's pending renormalisation changes no result") {
  const GridGeometry g = test::MakeGeometry(kNx, kNy, kNt, 0.1);
  const auto mask = test::RandomMask(g, 0.85, 61);
  auto tables = test::RandomTables(g, mask, RangeBinning{0.1, 6.5}, 1, 24, 62);
  const LikelihoodTable lt(tables->binning, BeamModelParams());
  const std::vector<MotionPlan> plans = Plans(g);
  // Plan 1 stays within the grid, plan 0 moves most mass off it; two in a row
  // apply the first's pending factor before the second.
  const std::vector<std::vector<int>> sequences{{1}, {0}, {1, 1}, {1, 0}, {0, 1}};
  const auto sequence = GENERATE_COPY(from_range(sequences));
  const int reader = GENERATE(range(0, test::kBeliefReaders));
  // A motion from a belief of mass 1.5 leaves a factor below 1 pending; from 3,
  // none (it renormalises at once).
  const float mass = GENERATE(1.0f, 1.5f, 3.0f);
  INFO("plans " << sequence.front() << (sequence.size() > 1 ? " then " : "")
                << (sequence.size() > 1 ? std::to_string(sequence.back()) : "") << ", reader "
                << reader << ", mass " << mass);
  ReferenceBackend reference(tables, mask);
  CpuBackend pending(tables, mask, 2), looked(tables, mask, 2);
  Belief start = test::RandomBelief(g, mask, 63);
  for (std::size_t i = 0; i < g.padded_size(); ++i) start.data()[i] *= mass;
  for (FilterBackend* b : std::initializer_list<FilterBackend*>{&reference, &pending, &looked}) {
    b->SetBelief(start);
  }
  for (int p : sequence) {
    const double kept = reference.ApplyMotion(plans[p]).mass_kept;
    CHECK(pending.ApplyMotion(plans[p]).mass_kept == Approx(kept).epsilon(1e-5));
    looked.ApplyMotion(plans[p]);
    looked.GetBelief();
  }
  test::ReaderInputs in;
  in.beams = Beams(*tables, lt, 24, 64);
  in.table = &tables->tables[0];
  in.offsets = {0, 5};
  in.num_bins = lt.num_bins();
  for (int s = 0; s < lt.num_bins(); ++s) {
    for (int d = 0; d < lt.num_bins(); ++d) in.likelihood.push_back(lt.Probability(s, d));
  }
  in.exhaustive_offset = 3;
  in.motion = plans[2];
  const std::vector<double> got = test::ReadThenScan(pending, reader, in);
  const std::vector<double> want = test::ReadThenScan(looked, reader, in);
  const std::vector<double> ref = test::ReadThenScan(reference, reader, in);
  REQUIRE(got.size() == want.size());
  for (std::size_t i = 0; i < got.size(); ++i) {
    CHECK(got[i] == want[i]);
    CHECK(got[i] == Approx(ref[i]).epsilon(1e-5).margin(1e-9));
  }
  const std::size_t bytes = g.padded_size() * sizeof(float);
  CHECK(std::memcmp(pending.GetBelief().data(), looked.GetBelief().data(), bytes) == 0);
  CheckSame(reference, pending);
}

TEST_CASE("CpuBackend on a belief with no mass: nothing is kept") {
  const GridGeometry g = test::MakeGeometry(kNx, kNy, kNt, 0.1);
  const auto mask = test::RandomMask(g, 0.85, 21);
  auto tables = test::RandomTables(g, mask, RangeBinning{0.1, 6.5}, 1, 1, 22);
  const LikelihoodTable lt(tables->binning, BeamModelParams());
  CpuBackend cpu(tables, mask, 2);
  ReferenceBackend reference(tables, mask);
  for (FilterBackend* b :
       {static_cast<FilterBackend*>(&cpu), static_cast<FilterBackend*>(&reference)}) {
    b->SetBelief(Belief(g));
    CHECK(b->Normalize() == 0);
    CHECK(b->ApplyBeams(Beams(*tables, lt, 1, 1)).mass_kept == 0);
    CHECK(b->ApplyMotion(Plans(g)[0]).mass_kept == 0);
    CHECK(b->Entropy() == 0);
  }
}

TEST_CASE("a backend's own belief, changed in place and handed back, is taken up") {
  const GridGeometry g = test::MakeGeometry(kNx, kNy, kNt, 0.1);
  const auto mask = test::RandomMask(g, 0.85, 31);
  auto tables = test::RandomTables(g, mask, RangeBinning{0.1, 6.5}, 1, 1, 32);
  const LikelihoodTable lt(tables->binning, BeamModelParams());
  CpuBackend cpu(tables, mask, 2), fresh(tables, mask, 2);
  ReferenceBackend reference(tables, mask);
  // Slice 3 holds mass in rows 5-7 only; the edit moves it to rows 15-16, outside
  // the span the CPU backend kept for the slice: the hand-back must renew it.
  const Belief start = SparseBelief(g, mask);
  Belief edited = start;
  for (int iy = 5; iy <= 7; ++iy) {
    for (int ix = 0; ix < g.nx(); ++ix) {
      const float v = edited.At(3, iy, ix);
      edited.At(3, iy, ix) = 0;
      edited.At(3, iy + 10, ix) += mask[(iy + 10) * g.row_stride() + ix] ? v : 0;
    }
  }
  fresh.SetBelief(edited);
  for (FilterBackend* b :
       {static_cast<FilterBackend*>(&cpu), static_cast<FilterBackend*>(&reference)}) {
    b->SetBelief(start);
    Belief& own = const_cast<Belief&>(b->GetBelief());
    std::memcpy(own.data(), edited.data(), g.padded_size() * sizeof(float));
    b->SetBelief(own);
    CHECK(b->GetBelief().data() == own.data());
  }
  const MotionPlan plan = Plans(g)[1];
  const double kept = fresh.ApplyMotion(plan).mass_kept;
  CHECK(cpu.ApplyMotion(plan).mass_kept == kept);
  CHECK(reference.ApplyMotion(plan).mass_kept == Approx(kept).epsilon(1e-5));
  CHECK(test::MaxRelativeDifference(cpu.GetBelief(), fresh.GetBelief()) == 0);
  const auto beams = Beams(*tables, lt, 1, 33);
  CHECK(cpu.ApplyBeams(beams).mass_kept == fresh.ApplyBeams(beams).mass_kept);
  CHECK(cpu.Entropy() == fresh.Entropy());
}

struct Trace {
  Belief belief;
  std::vector<double> numbers;  // mass kept and entropies, in order
};

// Runs a fixed sequence of updates on a CPU backend with `threads` threads over
// `nt` slices.
Trace RunSequence(int threads, bool sparse, int nt) {
  const GridGeometry g = test::MakeGeometry(kNx, kNy, nt, 0.1);
  const auto mask = test::RandomMask(g, 0.85, 41);
  auto tables = test::RandomTables(g, mask, RangeBinning{0.1, 6.5}, 3, 24, 42);
  const LikelihoodTable lt(tables->binning, BeamModelParams());
  CpuBackend cpu(tables, mask, threads);
  cpu.SetBelief(sparse ? SparseBelief(g, mask) : test::RandomBelief(g, mask, 43));
  Trace trace;
  const std::vector<MotionPlan> plans = Plans(g);
  for (std::size_t p = 0; p < plans.size(); ++p) {
    trace.numbers.push_back(cpu.ApplyMotion(plans[p]).mass_kept);
    trace.numbers.push_back(cpu.Entropy());
    trace.numbers.push_back(cpu.ApplyBeams(Beams(*tables, lt, p % 2 ? 1 : 24, 50 + p)).mass_kept);
    trace.numbers.push_back(cpu.Entropy());
  }
  trace.numbers.push_back(cpu.Normalize());
  trace.belief = cpu.GetBelief();
  return trace;
}

TEST_CASE("CpuBackend is deterministic across thread counts and runs") {
  const bool sparse = GENERATE(false, true);
  const int nt = GENERATE(kNt, kManyNt);
  INFO((sparse ? "sparse" : "random") << " belief, " << nt << " slices");
  const Trace one = RunSequence(1, sparse, nt);
  const Trace two = RunSequence(2, sparse, nt);
  const Trace again = RunSequence(2, sparse, nt);
  const Trace three = RunSequence(3, sparse, nt);
  const std::size_t bytes = one.belief.geometry().padded_size() * sizeof(float);
  CHECK(std::memcmp(one.belief.data(), two.belief.data(), bytes) == 0);
  CHECK(std::memcmp(two.belief.data(), again.belief.data(), bytes) == 0);
  CHECK(std::memcmp(one.belief.data(), three.belief.data(), bytes) == 0);
  REQUIRE(one.numbers.size() == two.numbers.size());
  for (std::size_t i = 0; i < one.numbers.size(); ++i) {
    INFO("number " << i);
    CHECK(one.numbers[i] == two.numbers[i]);
    CHECK(two.numbers[i] == again.numbers[i]);
    CHECK(one.numbers[i] == three.numbers[i]);
  }
}

}  // namespace
}  // namespace amloc
