// `exhaustive` (the literal double sum of eq. 6) and `exact` (E[H] = H − I(D; S)
// over the range histogram) on random and sparse beliefs with the real sonar ring
// and a laser rig, on the CPU backend and on the reference backend's host
// defaults; the range histograms of the two backends; what `validate` reports;
// and MutualInformation on cases worked by hand.
#include "engine/entropy/expected_entropy.h"

#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <memory>
#include <numeric>
#include <string>
#include <vector>

#include "engine/entropy/entropy_scheduler.h"
#include "tests/entropy/entropy_test_util.h"
#include "tests/support/backends.h"
#include "tests/support/grids.h"

namespace amloc {
namespace {

// Runs `method` for every sensor of `model` on a fresh backend holding `belief`.
EntropyReport Run(const std::string& backend_name, const GridMap& grid_map,
                  const std::shared_ptr<const SensorModel>& model, const Belief& belief,
                  EntropyMethod method, bool validate = false) {
  std::unique_ptr<ComputeBackend> backend =
      test::MakeBackend(backend_name, model->tables, grid_map.free);
  backend->SetBelief(belief);
  EntropyRequest request;
  request.method = method;
  request.validate = validate;
  return ComputeExpectedEntropies(*backend, grid_map, *model, request);
}

double MaxRelative(const std::vector<double>& a, const std::vector<double>& b) {
  REQUIRE(a.size() == b.size());
  double worst = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    worst = std::max(worst, std::fabs(a[i] - b[i]) / std::fabs(b[i]));
  }
  return worst;
}

// The histogram of belief mass per expected bin of sensor k, computed here from
// ExpectedBin and the belief in double, independent of any backend.
std::vector<double> DirectHistogram(const RangeTableSet& tables, const Belief& belief, int k) {
  const GridGeometry& g = belief.geometry();
  std::vector<double> h(tables.binning.num_bins(), 0.0);
  for (int it = 0; it < g.ntheta(); ++it) {
    for (int iy = 0; iy < g.ny(); ++iy) {
      for (int ix = 0; ix < g.nx(); ++ix)
        h[tables.ExpectedBin(k, it, iy, ix)] += belief.At(it, iy, ix);
    }
  }
  return h;
}

// A rig checked on the small room: its name, headings, and whether it is the sonar ring.
struct Rig {
  std::string name;
  int ntheta;
  bool sonar;
};

// The small room at 0.1 m with `rig`'s headings, and the rig's sensor model on it.
struct RigWorld {
  explicit RigWorld(const Rig& r)
      : rig(r),
        grid_map(test::SmallRoom(0.1, r.ntheta)),
        model(r.sonar ? test::SonarModel(*grid_map) : test::LaserModel(*grid_map)),
        tables(*model->tables),
        bins(model->likelihood.num_bins()) {}

  Rig rig;
  std::shared_ptr<const GridMap> grid_map;
  std::shared_ptr<const SensorModel> model;
  const RangeTableSet& tables;
  int bins;
};

TEST_CASE("exact and exhaustive agree to 1e-9 on random beliefs with real sensor models") {
  const RigWorld world(GENERATE(Rig{"sonar", 24, true}, Rig{"laser", 36, false}));
  const std::string backend = GENERATE(as<std::string>(), "reference", "cpu1", "cpu2");
  const auto& [rig, grid_map, model, tables, bins] = world;
  INFO(rig.name << " on " << backend);
  REQUIRE(model->rig.beams.size() == 24);
  // Real tables, one byte per bin: 64 sonar bins, 81 laser bins.
  REQUIRE(model->likelihood.num_bins() == (rig.sonar ? 64 : 81));
  for (const RangeTable& t : model->tables->tables) REQUIRE_FALSE(t.wide());

  struct Case {
    std::string name;
    Belief belief;
  };
  const std::vector<Case> cases = {
      {"random dense", test::RandomBelief(grid_map->geometry, grid_map->free, 7)},
      {"sparse (1% of cells, a third of the headings empty)",
       test::SparseBelief(*grid_map, 0.01, true, 8)},
  };
  for (const Case& c : cases) {
    INFO(c.name);
    const EntropyReport exact = Run(backend, *grid_map, model, c.belief, EntropyMethod::kExact);
    const EntropyReport exhaustive =
        Run(backend, *grid_map, model, c.belief, EntropyMethod::kExhaustive);
    REQUIRE(exact.expected_entropy.size() == 24);
    REQUIRE(exhaustive.expected_entropy.size() == 24);
    CHECK(MaxRelative(exact.expected_entropy, exhaustive.expected_entropy) < 1e-9);
    CHECK(exact.best == exhaustive.best);
    // Reading a sensor never raises the expected entropy, and these readings do inform.
    for (int i = 0; i < 24; ++i) {
      CHECK(exact.expected_entropy[i] <= exact.prior_entropy + 1e-12);
      CHECK(exact.expected_entropy[i] > 0);
    }
    CHECK(*std::min_element(exact.expected_entropy.begin(), exact.expected_entropy.end()) <
          exact.prior_entropy - 0.05);
    if (backend != "reference") {
      // The same sums on the reference backend's host defaults.
      const EntropyReport ref =
          Run("reference", *grid_map, model, c.belief, EntropyMethod::kExhaustive);
      CHECK(MaxRelative(exhaustive.expected_entropy, ref.expected_entropy) < 1e-9);
      CHECK(std::fabs(exact.prior_entropy - ref.prior_entropy) < 1e-9 * ref.prior_entropy);
    }
  }
}

TEST_CASE("RangeHistogram: CPU and reference backends agree, sparse beliefs included") {
  const RigWorld world(GENERATE(Rig{"sonar", 24, true}, Rig{"laser", 36, false}));
  const auto& [rig, grid_map, model, tables, bins] = world;
  INFO(rig.name);
  const std::vector<Belief> beliefs = {
      test::RandomBelief(grid_map->geometry, grid_map->free, 21),
      test::SparseBelief(*grid_map, 0.002, true, 22),
      test::SparseBelief(*grid_map, 0.3, false, 23),
  };
  for (std::size_t b = 0; b < beliefs.size(); ++b) {
    INFO("belief " << b);
    auto reference = test::MakeBackend("reference", model->tables, grid_map->free);
    auto cpu = test::MakeBackend("cpu2", model->tables, grid_map->free);
    reference->SetBelief(beliefs[b]);
    cpu->SetBelief(beliefs[b]);
    for (int k = 0; k < 24; ++k) {
      INFO("sensor " << k);
      const RangeTable& table = tables.tables[tables.beam_table[k]];
      const std::vector<double> want = DirectHistogram(tables, beliefs[b], k);
      const std::vector<double> r =
          reference->RangeHistograms(table, {tables.beam_offset[k]}, bins)[0];
      const std::vector<double> c = cpu->RangeHistograms(table, {tables.beam_offset[k]}, bins)[0];
      REQUIRE(r.size() == static_cast<std::size_t>(bins));
      REQUIRE(c.size() == static_cast<std::size_t>(bins));
      int occupied_bins = 0;
      for (int d = 0; d < bins; ++d) {
        // The reference adds in the same order as DirectHistogram: the same bits.
        CHECK(r[d] == want[d]);
        // The CPU backend adds per slice, then the slices: rounding only.
        CHECK(std::fabs(c[d] - r[d]) <= 1e-12 * std::max(r[d], 1e-300));
        occupied_bins += r[d] > 0;
      }
      CHECK(occupied_bins > 1);
      CHECK(std::accumulate(c.begin(), c.end(), 0.0) == Approx(1.0).epsilon(1e-6));
    }
  }
}

TEST_CASE("RangeHistograms: the θ sweep over bin changes matches each sensor's histogram") {
  // The sonar ring at 24 headings (one slice apart) and at 72 (three apart: the
  // ring sweep's lists at β mod 3), the laser's sensors not a ring.
  const RigWorld world(
      GENERATE(Rig{"sonar", 24, true}, Rig{"sonar", 72, true}, Rig{"laser", 36, false}));
  const auto& [rig, grid_map, model, tables, bins] = world;
  INFO(rig.name);
  // Dense beliefs take the sweep; the second also holds mass on non-free cells,
  // which the sweep must count in bin 0 like the reference.
  Belief spilled = test::RandomBelief(grid_map->geometry, grid_map->free, 24);
  for (int it = 0; it < rig.ntheta; it += 3) spilled.At(it, 0, 0) += 0.01f;
  const std::vector<Belief> beliefs = {test::RandomBelief(grid_map->geometry, grid_map->free, 21),
                                       spilled};
  for (std::size_t b = 0; b < beliefs.size(); ++b) {
    INFO("belief " << b);
    // Every sensor on table 0, with its offset shifted out of [0, ntheta) for some.
    std::vector<int> offsets, sensors;
    for (int k = 0; k < static_cast<int>(tables.beam_table.size()); ++k) {
      if (tables.beam_table[k] != 0) continue;
      sensors.push_back(k);
      offsets.push_back(tables.beam_offset[k] + (k % 3 == 0 ? rig.ntheta : 0));
    }
    REQUIRE(sensors.size() > 1);
    const RangeTable& table = tables.tables[0];
    auto one = test::MakeBackend("cpu1", model->tables, grid_map->free);
    auto two = test::MakeBackend("cpu2", model->tables, grid_map->free);
    one->SetBelief(beliefs[b]);
    two->SetBelief(beliefs[b]);
    const auto swept = two->RangeHistograms(table, offsets, bins);
    // The blocks are summed in a fixed order: the same bits on any thread count.
    CHECK(one->RangeHistograms(table, offsets, bins) == swept);
    REQUIRE(swept.size() == sensors.size());
    for (std::size_t i = 0; i < sensors.size(); ++i) {
      INFO("sensor " << sensors[i]);
      const std::vector<double> want = DirectHistogram(tables, beliefs[b], sensors[i]);
      REQUIRE(swept[i].size() == want.size());
      // Prefix sums and their differences: rounding at the scale of the column mass.
      for (int d = 0; d < bins; ++d) CHECK(std::fabs(swept[i][d] - want[d]) <= 1e-12);
    }
  }
}

TEST_CASE("validate reports the deviation from exhaustive and whether the best agrees") {
  const auto grid_map = test::SmallRoom(0.1, 24);
  const auto model = test::SonarModel(*grid_map);
  const Belief belief = test::SparseBelief(*grid_map, 0.05, false, 31);
  for (const EntropyMethod method : {EntropyMethod::kExact, EntropyMethod::kGaussian}) {
    INFO(EntropyMethodName(method));
    const EntropyReport report = Run("cpu2", *grid_map, model, belief, method, true);
    REQUIRE(report.validation.has_value());
    const EntropyValidation& v = *report.validation;
    // The reference values are exhaustive's own.
    const EntropyReport exhaustive =
        Run("cpu2", *grid_map, model, belief, EntropyMethod::kExhaustive);
    REQUIRE(v.exhaustive == exhaustive.expected_entropy);
    double max_abs = 0, max_rel = 0;
    for (std::size_t i = 0; i < v.exhaustive.size(); ++i) {
      const double d = std::fabs(report.expected_entropy[i] - v.exhaustive[i]);
      max_abs = std::max(max_abs, d);
      max_rel = std::max(max_rel, d / std::fabs(v.exhaustive[i]));
    }
    CHECK(v.max_abs_deviation == max_abs);
    CHECK(v.max_rel_deviation == max_rel);
    CHECK(v.exhaustive_best == exhaustive.best);
    CHECK(v.best_agrees == (v.exhaustive_best == report.best));
    CHECK(v.exhaustive_ms >= 0);
    if (method == EntropyMethod::kExact) {
      CHECK(v.max_rel_deviation < 1e-9);
      CHECK(v.best_agrees);
    } else {
      // Six Gaussians cannot stand for this spread belief: the mixture's cells hold
      // little of its mass, so the scheduler gave exact's values and says why.
      REQUIRE(report.gaussian.has_value());
      CHECK(report.gaussian->coverage < 0.7);
      CHECK(report.fallback.find("of the belief") != std::string::npos);
      CHECK(v.max_rel_deviation < 1e-9);
    }
  }
  // Without validate there is no validation.
  CHECK_FALSE(Run("cpu2", *grid_map, model, belief, EntropyMethod::kExact).validation.has_value());
}

TEST_CASE("ComputeExpectedEntropies: asked sensors only, in the order asked, and the prior") {
  const auto grid_map = test::SmallRoom(0.1, 24);
  const auto model = test::SonarModel(*grid_map);
  auto backend = test::MakeBackend("cpu2", model->tables, grid_map->free);
  backend->SetBelief(test::Uniform(*grid_map));
  EntropyRequest all;
  const EntropyReport every = ComputeExpectedEntropies(*backend, *grid_map, *model, all);
  REQUIRE(every.sensors.size() == 24);
  // The uniform belief's entropy is log of the number of free cells (eq. 3).
  const double cells = static_cast<double>(grid_map->free_cells) * grid_map->geometry.ntheta();
  CHECK(every.prior_entropy == Approx(std::log(cells)).epsilon(1e-9));
  EntropyRequest some;
  some.sensors = {17, 3, 9};
  const EntropyReport asked = ComputeExpectedEntropies(*backend, *grid_map, *model, some);
  REQUIRE(asked.sensors == some.sensors);
  REQUIRE(asked.expected_entropy.size() == 3);
  for (int i = 0; i < 3; ++i)
    CHECK(asked.expected_entropy[i] == every.expected_entropy[some.sensors[i]]);
  const int best = static_cast<int>(
      std::min_element(asked.expected_entropy.begin(), asked.expected_entropy.end()) -
      asked.expected_entropy.begin());
  CHECK(asked.best == some.sensors[best]);
  CHECK(every.ran_on == backend->Describe());
}

TEST_CASE("Entropy method names: each parses back, an unknown one is an error naming the field") {
  for (const EntropyMethod m :
       {EntropyMethod::kExhaustive, EntropyMethod::kExact, EntropyMethod::kGaussian}) {
    Result<EntropyMethod> parsed = ParseName(EntropyMethodName(m), kEntropyMethodNames, "method");
    REQUIRE(parsed.ok());
    CHECK(parsed.value() == m);
  }
  Result<EntropyMethod> bad = ParseName("sampled", kEntropyMethodNames, "method");
  REQUIRE_FALSE(bad.ok());
  CHECK(bad.error().field == "method");
  CHECK(bad.error().message == "expected exhaustive, exact or gaussian, got 'sampled'");
  CHECK(std::string(NameOf(static_cast<EntropyMethod>(7), kEntropyMethodNames)) == "?");
}

double BinaryEntropy(double p) {
  double h = 0;
  if (p > 0) h -= p * std::log(p);
  if (p < 1) h -= (1 - p) * std::log(1 - p);
  return h;
}

TEST_CASE("MutualInformation: zero for a delta histogram") {
  const LikelihoodTable m(RangeBinning{0.1, 6.5}, BeamModelParams());
  for (const int d : {0, 10, 40, 65}) {
    std::vector<double> delta(m.num_bins(), 0.0);
    delta[d] = 1.0;
    CHECK(std::fabs(MutualInformation(delta, m)) < 1e-12);
  }
}

TEST_CASE("MutualInformation: H(S) - H(S|D) on a two-bin table, and the KL form") {
  // One bin of 1 m below a 1 m maximum range, plus the max-range bin: |S| = |D| = 2.
  const LikelihoodTable m(RangeBinning{1.0, 1.0}, BeamModelParams());
  REQUIRE(m.num_bins() == 2);
  const double m00 = m.Probability(0, 0), m01 = m.Probability(0, 1);
  REQUIRE(m00 + m.Probability(1, 0) == Approx(1.0));
  REQUIRE(m01 + m.Probability(1, 1) == Approx(1.0));
  REQUIRE(m00 != Approx(m01));  // the two expected ranges read differently
  for (const double a : {0.5, 0.2, 0.9}) {
    INFO("A = (" << a << ", " << 1 - a << ")");
    // H(S) with P(S = 0) = a·M00 + (1 − a)·M01, minus H(S | D) = a·h(M00) + (1 − a)·h(M01).
    const double analytic = BinaryEntropy(a * m00 + (1 - a) * m01) -
                            (a * BinaryEntropy(m00) + (1 - a) * BinaryEntropy(m01));
    // The same as Σ p(s, d) ln(p(s, d) / (p(s) p(d))).
    double kl = 0;
    const double pd[2] = {a, 1 - a};
    for (int s = 0; s < 2; ++s) {
      const double ps = m.Probability(s, 0) * pd[0] + m.Probability(s, 1) * pd[1];
      for (int d = 0; d < 2; ++d) {
        const double joint = m.Probability(s, d) * pd[d];
        if (joint > 0) kl += joint * std::log(joint / (ps * pd[d]));
      }
    }
    const double got = MutualInformation({a, 1 - a}, m);
    CHECK(got == Approx(analytic).epsilon(1e-12));
    CHECK(got == Approx(kl).epsilon(1e-12));
    CHECK(got > 0);
    CHECK(got < std::log(2.0));
  }
}

}  // namespace
}  // namespace amloc
