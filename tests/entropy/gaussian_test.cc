// The paper's §3.4 approximation: FitGaussianMixture recovers a synthetic
// mixture, SampleMixture keeps the weights, and `gaussian` E[H] is close to
// `exact` on concentrated beliefs and far from it on spread ones.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <memory>
#include <vector>

#include "engine/entropy/entropy_scheduler.h"
#include "engine/entropy/gaussian_mixture.h"
#include "tests/entropy/entropy_test_util.h"
#include "tests/support/backends.h"
#include "tests/support/grids.h"

namespace amloc {
namespace {

double MaxAbsDifference(const std::vector<double>& a, const std::vector<double>& b) {
  REQUIRE(a.size() == b.size());
  double worst = 0;
  for (std::size_t i = 0; i < a.size(); ++i) worst = std::max(worst, std::fabs(a[i] - b[i]));
  return worst;
}

// Gaussian and exact E[H] for every sonar, from one backend holding `belief`.
struct Pair {
  EntropyReport gaussian, exact;
};
Pair GaussianAndExact(const GridMap& grid_map, const SensorModel& model, const Belief& belief) {
  auto backend = test::MakeBackend("cpu2", model.tables, grid_map.free);
  backend->SetBelief(belief);
  EntropyRequest request;
  request.method = EntropyMethod::kGaussian;
  request.gaussian_fallback = false;  // the paper's method as it is
  Pair p;
  p.gaussian = ComputeExpectedEntropies(*backend, grid_map, model, request);
  request.method = EntropyMethod::kExact;
  p.exact = ComputeExpectedEntropies(*backend, grid_map, model, request);
  return p;
}

TEST_CASE("FitGaussianMixture recovers the means, weights and spreads of two blobs") {
  // 5° headings; one blob sits on θ = 0, so its mean must be taken on the circle.
  const auto grid_map = test::SmallRoom(0.1, 72);
  const test::Blob a{0.85, 1.45, 0.0, 0.12, DegreesToRadians(4), 0.7};
  const test::Blob b{2.45, 1.35, DegreesToRadians(200), 0.10, DegreesToRadians(5), 0.3};
  const Belief belief = test::BlobBelief(*grid_map, {a, b});
  const std::vector<GaussianComponent> mixture = FitGaussianMixture(belief, MixtureParams());
  REQUIRE(mixture.size() == 2);
  // Strongest first.
  const GaussianComponent& ca = mixture[0];
  const GaussianComponent& cb = mixture[1];
  const double res = grid_map->geometry.xy_res(), bin = grid_map->geometry.theta_res();
  for (const auto& [c, blob] : {std::pair{ca, a}, std::pair{cb, b}}) {
    INFO("blob at " << blob.x << ", " << blob.y);
    CHECK(c.weight == Approx(blob.weight).margin(0.01));
    // Means within a tenth of a cell and of a bin (the blob is sampled at cell centres).
    CHECK(std::fabs(c.mean.x() - blob.x) < 0.1 * res);
    CHECK(std::fabs(c.mean.y() - blob.y) < 0.1 * res);
    CHECK(std::fabs(WrapAngle(c.mean.z() - blob.theta)) < 0.1 * bin);
    // Spreads within 10 % (the fit adds a quarter cell and bin squared; a cell-centre
    // sampling of a Gaussian adds about a twelfth of a cell squared).
    CHECK(std::sqrt(c.covariance(0, 0)) == Approx(blob.sigma_xy).epsilon(0.1));
    CHECK(std::sqrt(c.covariance(1, 1)) == Approx(blob.sigma_xy).epsilon(0.1));
    CHECK(std::sqrt(c.covariance(2, 2)) == Approx(blob.sigma_theta).epsilon(0.1));
    // Axis-aligned blobs: no correlation to speak of.
    CHECK(std::fabs(c.covariance(0, 1)) < 0.05 * blob.sigma_xy * blob.sigma_xy);
  }
  CHECK(ca.weight + cb.weight == Approx(1.0));

  // The sampled mixture sums to 1 and gives each component its weight.
  const std::vector<WeightedCell> cells =
      SampleMixture(mixture, grid_map->geometry, MixtureParams());
  double total = 0, near_a = 0;
  for (const WeightedCell& cell : cells) {
    total += cell.weight;
    if (std::fabs(grid_map->geometry.CellCenterX(cell.ix) - a.x) < 1.0) near_a += cell.weight;
  }
  CHECK(total == Approx(1.0).epsilon(1e-12));
  CHECK(near_a == Approx(0.7).margin(0.01));

  // An empty belief has no mixture.
  CHECK(FitGaussianMixture(Belief(grid_map->geometry), MixtureParams()).empty());
}

TEST_CASE("FitGaussianMixture keeps at most m components and merges close maxima") {
  const auto grid_map = test::SmallRoom(0.1, 72);
  std::vector<test::Blob> blobs;
  for (int i = 0; i < 5; ++i) {
    blobs.push_back(
        {0.45 + 0.5 * i, 1.75, DegreesToRadians(40 * i), 0.08, DegreesToRadians(5), 1.0 + i});
  }
  const Belief belief = test::BlobBelief(*grid_map, blobs);
  MixtureParams three;
  three.components = 3;
  const std::vector<GaussianComponent> strongest = FitGaussianMixture(belief, three);
  REQUIRE(strongest.size() == 3);
  // The three heaviest blobs, heaviest first.
  for (int j = 0; j < 3; ++j) CHECK(strongest[j].mean.x() == Approx(blobs[4 - j].x).margin(0.02));
  MixtureParams wide;
  wide.merge_radius_xy = 0.7;  // neighbours 0.5 m apart merge into the stronger one
  wide.merge_radius_theta = kPi;
  CHECK(FitGaussianMixture(belief, wide).size() < 5);
}

// Returns the largest I(D; S) = H − E[H] over the sensors.
double MaxInformation(const EntropyReport& r) {
  double most = 0;
  for (double e : r.expected_entropy) most = std::max(most, r.prior_entropy - e);
  return most;
}

TEST_CASE("gaussian is within 0.03 nats of exact on concentrated beliefs") {
  const auto grid_map = test::SmallRoom(0.1, 72);
  const auto model = test::SonarModel(*grid_map);
  const std::vector<std::vector<test::Blob>> beliefs = {
      // one tight pose, beside the box
      {{1.05, 0.55, DegreesToRadians(30), 0.1, DegreesToRadians(5), 1.0}},
      // two hypotheses
      {{0.65, 1.55, DegreesToRadians(90), 0.12, DegreesToRadians(6), 0.6},
       {2.65, 0.75, DegreesToRadians(270), 0.12, DegreesToRadians(6), 0.4}},
      // four blobs of different weights and spreads
      {{0.45, 0.45, DegreesToRadians(0), 0.1, DegreesToRadians(5), 0.4},
       {2.55, 1.65, DegreesToRadians(180), 0.15, DegreesToRadians(8), 0.3},
       {1.25, 1.65, DegreesToRadians(120), 0.1, DegreesToRadians(5), 0.2},
       {2.25, 0.85, DegreesToRadians(315), 0.08, DegreesToRadians(4), 0.1}},
  };
  // The stated tolerance. Measured (sonar ring, 0.1 m / 5° grid, default
  // MixtureParams): 0.0186, 0.0055 and 0.0114 nats for the three beliefs, where
  // I(D; S) ranges over 0.06–0.48, 0.14–0.61 and 0.14–0.64 nats across the sonars.
  constexpr double kTolerance = 0.03;
  for (std::size_t i = 0; i < beliefs.size(); ++i) {
    const Pair p = GaussianAndExact(*grid_map, *model, test::BlobBelief(*grid_map, beliefs[i]));
    const double deviation =
        MaxAbsDifference(p.gaussian.expected_entropy, p.exact.expected_entropy);
    INFO("belief " << i << " (" << beliefs[i].size() << " blobs): max |gaussian - exact| "
                   << deviation << " nats, largest I " << MaxInformation(p.exact));
    CHECK(deviation < kTolerance);
    CHECK(p.gaussian.prior_entropy == p.exact.prior_entropy);
    CHECK(p.gaussian.ran_on == "host");
    // Its choice may differ where sensors nearly tie (it does for belief 0: sonar
    // 23 against exact's 5), but then it costs at most twice the tolerance.
    const double regret =
        p.exact.expected_entropy[p.gaussian.best] - p.exact.expected_entropy[p.exact.best];
    CHECK(regret < 2 * kTolerance);
  }
}

TEST_CASE("the scheduler keeps the mixture where its check trusts it, and exact elsewhere") {
  const auto grid_map = test::SmallRoom(0.1, 72);
  const auto model = test::SonarModel(*grid_map);
  auto backend = test::MakeBackend("cpu2", model->tables, grid_map->free);
  EntropyRequest request;
  request.method = EntropyMethod::kGaussian;
  request.validate = true;
  // One tight pose: the mixture's cells hold nearly all the mass and agree with it.
  backend->SetBelief(test::BlobBelief(
      *grid_map, {{1.05, 0.55, DegreesToRadians(30), 0.1, DegreesToRadians(5), 1.0}}));
  const EntropyReport tight = ComputeExpectedEntropies(*backend, *grid_map, *model, request);
  REQUIRE(tight.gaussian.has_value());
  INFO("tight: coverage " << tight.gaussian->coverage << ", gap " << tight.gaussian->shape_gap);
  CHECK(tight.fallback.empty());
  CHECK(tight.expected_entropy == tight.gaussian->expected_entropy);
  CHECK(tight.gaussian->coverage >= request.trust.min_coverage);
  CHECK(tight.validation->max_abs_deviation < 0.05);
  CHECK(tight.ran_on == "host");
  // A uniform belief: the check distrusts the mixture, exact's values are given.
  backend->SetBelief(test::Uniform(*grid_map));
  const EntropyReport spread = ComputeExpectedEntropies(*backend, *grid_map, *model, request);
  CHECK(spread.fallback.find("of the belief") != std::string::npos);
  CHECK(spread.validation->max_abs_deviation < 1e-9);
  CHECK(spread.ran_on != "host");
  // Asked for the paper's method as it is, the scheduler gives the mixture's values.
  request.gaussian_fallback = false;
  const EntropyReport raw = ComputeExpectedEntropies(*backend, *grid_map, *model, request);
  CHECK(raw.fallback.empty());
  CHECK(raw.validation->max_abs_deviation > 0.3);
}

TEST_CASE("gaussian fails on spread beliefs (documented): far from exact on a uniform belief") {
  const auto grid_map = test::SmallRoom(0.1, 72);
  const auto model = test::SonarModel(*grid_map);
  // Six Gaussians around arbitrary maxima of a flat belief say nothing about how
  // its mass spreads over expected ranges. Measured: 0.43 nats on the uniform
  // belief (74 % of I = 0.58) and 0.22 nats on a random dense one (38 %), 7–14
  // times the concentrated-belief tolerance.
  struct Case {
    bool uniform;
    double at_least;
  };
  for (const Case c : {Case{true, 0.3}, Case{false, 0.15}}) {
    const Belief belief = c.uniform ? test::Uniform(*grid_map)
                                    : test::RandomBelief(grid_map->geometry, grid_map->free, 5);
    const Pair p = GaussianAndExact(*grid_map, *model, belief);
    const double deviation =
        MaxAbsDifference(p.gaussian.expected_entropy, p.exact.expected_entropy);
    INFO((c.uniform ? "uniform" : "random dense")
         << ": max |gaussian - exact| " << deviation << " nats, largest I "
         << MaxInformation(p.exact));
    CHECK(deviation > c.at_least);
    CHECK(deviation > 0.25 * MaxInformation(p.exact));
  }
}

}  // namespace
}  // namespace amloc
