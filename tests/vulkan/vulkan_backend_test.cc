// Every operation of the Vulkan backend against the ReferenceBackend (and the
// CpuBackend), by normalized error per case, on random, sparse and peaked beliefs,
// with double reductions on the device and with float partials summed on the host.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <random>

#include "engine/backend/cpu_backend.h"
#include "engine/backend/reference_backend.h"
#include "engine/filter/motion_model.h"
#include "engine/registry/backend_registry.h"
#include "tests/support/belief_readers.h"
#include "tests/vulkan/vulkan_test_util.h"

namespace amloc::testing {
namespace {

constexpr double kMaxNmse = 1e-10;

std::vector<NamedBelief> Beliefs(const SyntheticGrid& grid) {
  return {{"random", RandomBelief(grid, 7)},
          {"sparse", SparseBelief(grid, 25, 11)},
          {"blob", BlobBelief(grid, grid.geometry.nx() * 0.4, grid.geometry.ny() * 0.6, 2.5)}};
}

// Log-likelihood rows, one per beam, of negative values (log of (0.01, 1]).
std::vector<std::vector<float>> LogRows(int beams, int bins, std::uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> p(0.01, 1.0);
  std::vector<std::vector<float>> rows(beams, std::vector<float>(bins));
  for (auto& row : rows) {
    for (float& v : row) v = static_cast<float>(std::log(p(rng)));
  }
  return rows;
}

void CheckClose(double got, double want, double rel, const std::string& what) {
  INFO(what << ": got " << got << " want " << want);
  CHECK(std::abs(got - want) <= rel * std::max(1e-300, std::abs(want)));
}

// Applies `update` to the reference, the Vulkan and the CPU backend, prints the
// Vulkan belief's errors, and checks its belief and mass kept against both;
// `what` names the update.
template <typename Update>
void CheckUpdate(const std::string& what, FilterBackend& reference, FilterBackend& vk,
                 FilterBackend& cpu, const Update& update) {
  const double want = update(reference).mass_kept;
  const double got = update(vk).mass_kept;
  const double cpu_mass = update(cpu).mass_kept;
  const double nmse = Nmse(vk.GetBelief(), reference.GetBelief());
  const double nmse_cpu = Nmse(vk.GetBelief(), cpu.GetBelief());
  std::printf("NMSE %s: vs reference %.3g, vs cpu %.3g\n", what.c_str(), nmse, nmse_cpu);
  INFO(what);
  CHECK(nmse < kMaxNmse);
  CHECK(nmse_cpu < kMaxNmse);
  CheckClose(got, want, 1e-5, "mass kept");
  CheckClose(got, cpu_mass, 1e-5, "mass kept vs cpu");
}

}  // namespace

TEST_CASE("Vulkan: the belief round-trips exactly and stays resident") {
  AMLOC_SKIP_WITHOUT_VULKAN();
  const SyntheticGrid grid = MakeSyntheticGrid(37, 23, 12, 64, 1, 1);
  auto vk = MakeVulkan(grid, false);
  INFO(vk->Describe());
  CHECK(vk->Describe().find("vulkan") == 0);
  CHECK(vk->Supports(BackendOp::kMotion));
  CHECK(vk->Supports(BackendOp::kBeams));
  CHECK(vk->Supports(BackendOp::kNormalize));
  CHECK(vk->Supports(BackendOp::kEntropy));
  const Belief belief = RandomBelief(grid, 3);
  vk->SetBelief(belief);
  // Normalize moves the data through the device (a download after a dispatch).
  vk->Normalize();
  const Belief& back = vk->GetBelief();
  CHECK(Nmse(back, belief) < 1e-12);
  REQUIRE(vk->status().ok());
}

TEST_CASE("Vulkan: its belief, changed in place and handed back, is uploaded") {
  AMLOC_SKIP_WITHOUT_VULKAN();
  const SyntheticGrid grid = MakeSyntheticGrid(37, 23, 12, 64, 1, 1);
  auto vk = MakeVulkan(grid, false);
  vk->SetBelief(RandomBelief(grid, 3));
  vk->Normalize();  // the belief now lives on the device; GetBelief downloads it
  const Belief edited = BlobBelief(grid, 10, 8, 2.0);
  Belief& own = const_cast<Belief&>(vk->GetBelief());
  std::memcpy(own.data(), edited.data(), grid.geometry.padded_size() * sizeof(float));
  vk->SetBelief(own);
  ReferenceBackend reference(grid.tables, grid.free_mask);
  reference.SetBelief(edited);
  CheckClose(vk->Entropy(), reference.Entropy(), 1e-6, "entropy after the hand-back");
  CHECK(vk->ArgMax() == reference.ArgMax());
  REQUIRE(vk->status().ok());
}

TEST_CASE("Vulkan: motion update matches the reference") {
  AMLOC_SKIP_WITHOUT_VULKAN();
  // The θ pass mixes groups of eight output slices: with 12 and 14 headings the
  // last group holds four and six, with 16 both are full.
  const int ntheta = GENERATE(12, 14, 16);
  INFO(ntheta << " headings");
  const SyntheticGrid grid = MakeSyntheticGrid(37, 23, ntheta, 64, 1, 2);
  ReferenceBackend reference(grid.tables, grid.free_mask);
  CpuBackend cpu(grid.tables, grid.free_mask, 1);
  const OdometryNoise noise;
  // Includes shifts far larger than the row padding (2.5 m = 25 cells > 11).
  const std::vector<OdometryIncrement> increments = {
      {0.3, 0.45, -0.2}, {0.0, 2.5, 0.0}, {1.0, 0.05, 0.5}, {-2.0, 0.8, 3.0}};
  for (bool float_partials : {false, true}) {
    auto vk = MakeVulkan(grid, float_partials);
    for (const NamedBelief& start : Beliefs(grid)) {
      for (std::size_t k = 0; k < increments.size(); ++k) {
        const MotionPlan plan = PlanMotion(increments[k], noise, grid.geometry);
        reference.SetBelief(start.belief);
        cpu.SetBelief(start.belief);
        vk->SetBelief(start.belief);
        CheckUpdate(
            "motion " + start.name + " plan " + std::to_string(k) + " " + Partials(float_partials),
            reference, *vk, cpu, [&](FilterBackend& backend) { return backend.ApplyMotion(plan); });
      }
    }
    REQUIRE(vk->status().ok());
  }
}

TEST_CASE("Vulkan: a motion's pending renormalisation reaches every reader") {
  AMLOC_SKIP_WITHOUT_VULKAN();
  const int bins = 64;
  const SyntheticGrid grid = MakeSyntheticGrid(31, 19, 12, bins, 1, 57);
  ReferenceBackend reference(grid.tables, grid.free_mask);
  const OdometryNoise noise;
  // Plan 0 moves most of the mass off the grid; plan 1 keeps most of it.
  const std::vector<MotionPlan> plans = {PlanMotion({0.0, 2.0, 0.3}, noise, grid.geometry),
                                         PlanMotion({0.2, 0.3, -0.1}, noise, grid.geometry)};
  const std::vector<std::vector<float>> rows = LogRows(6, bins, 59);
  std::vector<BeamLikelihood> beams;
  for (int k = 0; k < 6; ++k) beams.push_back(BeamLikelihood{0, 2 * k, rows[k].data()});
  std::vector<double> likelihood(bins * bins, 0.0);
  for (int d = 0; d < bins; ++d) {
    for (int s = std::max(0, d - 1); s <= std::min(bins - 1, d + 1); ++s) {
      likelihood[s * bins + d] = d == s ? 0.5 : 0.25;
    }
  }
  test::ReaderInputs in;
  in.beams = beams;
  in.table = &grid.tables->tables[0];
  in.offsets = {0, 5};
  in.num_bins = bins;
  in.likelihood = likelihood;
  in.exhaustive_offset = 3;
  in.motion = plans[1];
  const std::vector<std::vector<int>> sequences{{0}, {1}, {0, 1}};
  for (bool float_partials : {false, true}) {
    auto vk = MakeVulkan(grid, float_partials, /*profile=*/true);
    // The motion ends without a scaling pass, and the scan after it needs one only
    // for its own renormalisation.
    auto scale_passes = [&] {
      int count = 0;
      for (const vulkan::DispatchTiming& t : vk->last_timings()) count += t.shader == "scale";
      return count;
    };
    vk->SetBelief(RandomBelief(grid, 61));
    vk->ApplyMotion(plans[1]);
    CHECK(scale_passes() == 0);
    vk->ApplyBeams(beams);
    CHECK(scale_passes() == 1);
    for (const std::vector<int>& sequence : sequences) {
      // From mass 1.5 the factor left pending is below 1; from 3 there is none (the
      // motion renormalises at once).
      for (float mass : {1.0f, 1.5f, 3.0f}) {
        for (int reader = 0; reader < test::kBeliefReaders; ++reader) {
          INFO("plans " << sequence.front() << (sequence.size() > 1 ? " then 1" : "") << ", mass "
                        << mass << ", reader " << reader << " " << Partials(float_partials));
          Belief start = RandomBelief(grid, 61);
          for (std::size_t i = 0; i < grid.geometry.padded_size(); ++i) start.data()[i] *= mass;
          reference.SetBelief(start);
          vk->SetBelief(start);
          for (int p : sequence) {
            const double kept = reference.ApplyMotion(plans[p]).mass_kept;
            CheckClose(vk->ApplyMotion(plans[p]).mass_kept, kept, 1e-5, "motion's mass kept");
          }
          const std::vector<double> want = test::ReadThenScan(reference, reader, in);
          const std::vector<double> got = test::ReadThenScan(*vk, reader, in);
          REQUIRE(got.size() == want.size());
          for (std::size_t i = 0; i < got.size(); ++i) {
            INFO("value " << i);
            CHECK(got[i] == Approx(want[i]).epsilon(1e-5).margin(1e-9));
          }
          CHECK(Nmse(vk->GetBelief(), reference.GetBelief()) < kMaxNmse);
        }
      }
    }
    REQUIRE(vk->status().ok());
  }
}

TEST_CASE("Vulkan: sensor update matches the reference, uint8 and uint16 tables") {
  AMLOC_SKIP_WITHOUT_VULKAN();
  for (int bins : {64, 301}) {
    const SyntheticGrid grid = MakeSyntheticGrid(29, 19, 16, bins, 2, 5);
    ReferenceBackend reference(grid.tables, grid.free_mask);
    CpuBackend cpu(grid.tables, grid.free_mask, 1);
    const std::vector<std::vector<float>> rows = LogRows(24, bins, 9);
    // 24 beams: runs on table 0 and table 1, and one alternation, with offsets.
    std::vector<BeamLikelihood> beams;
    for (int k = 0; k < 24; ++k) {
      const int table = (k < 10 || k == 15) ? 0 : 1;
      beams.push_back(BeamLikelihood{table, (k * 5) % 16, rows[k].data()});
    }
    for (bool float_partials : {false, true}) {
      auto vk = MakeVulkan(grid, float_partials);
      for (const NamedBelief& start : Beliefs(grid)) {
        reference.SetBelief(start.belief);
        cpu.SetBelief(start.belief);
        vk->SetBelief(start.belief);
        // Two updates in a row: the second sees the first's flushed zeros.
        for (int round = 0; round < 2; ++round) {
          CheckUpdate("beams " + start.name + " bins " + std::to_string(bins) + " round " +
                          std::to_string(round) + " " + Partials(float_partials),
                      reference, *vk, cpu,
                      [&](FilterBackend& backend) { return backend.ApplyBeams(beams); });
        }
      }
      REQUIRE(vk->status().ok());
    }
  }
}

TEST_CASE("Vulkan: normalization and entropy match the reference") {
  AMLOC_SKIP_WITHOUT_VULKAN();
  const SyntheticGrid grid = MakeSyntheticGrid(41, 17, 8, 64, 1, 4);
  ReferenceBackend reference(grid.tables, grid.free_mask);
  for (bool float_partials : {false, true}) {
    auto vk = MakeVulkan(grid, float_partials);
    for (const NamedBelief& start : Beliefs(grid)) {
      // An unnormalised belief: ×3.
      Belief scaled = start.belief;
      for (std::size_t i = 0; i < scaled.geometry().padded_size(); ++i) scaled.data()[i] *= 3.0f;
      reference.SetBelief(scaled);
      vk->SetBelief(scaled);
      CheckClose(vk->Entropy(), reference.Entropy(), 1e-6, start.name + " entropy, unnormalised");
      CheckClose(vk->Normalize(), reference.Normalize(), 1e-7, start.name + " mass");
      const double nmse = Nmse(vk->GetBelief(), reference.GetBelief());
      const double h_vk = vk->Entropy(), h_ref = reference.Entropy();
      std::printf("NMSE normalize %-6s %s: %.3g; entropy %.9f vs %.9f (rel %.2g)\n",
                  start.name.c_str(), Partials(float_partials), nmse, h_vk, h_ref,
                  std::abs(h_vk - h_ref) / h_ref);
      CHECK(nmse < 1e-12);
      CheckClose(h_vk, h_ref, 1e-6, start.name + " entropy");
    }
    REQUIRE(vk->status().ok());
  }
}

TEST_CASE("Vulkan: entropy of a uniform belief is ln(cells) (analytic)") {
  AMLOC_SKIP_WITHOUT_VULKAN();
  const SyntheticGrid grid = MakeSyntheticGrid(40, 25, 10, 64, 1, 8);
  auto vk = MakeVulkan(grid, false);
  const Belief uniform = UniformBelief(grid.geometry, grid.free_mask.data());
  std::size_t free_cells = 0;
  for (int iy = 0; iy < 25; ++iy) {
    for (int ix = 0; ix < 40; ++ix)
      free_cells += grid.free_mask[iy * grid.geometry.row_stride() + ix];
  }
  vk->SetBelief(uniform);
  CheckClose(vk->Entropy(), std::log(static_cast<double>(free_cells * 10)), 1e-6, "entropy");
}

TEST_CASE("Vulkan: results repeat bit for bit") {
  AMLOC_SKIP_WITHOUT_VULKAN();
  const SyntheticGrid grid = MakeSyntheticGrid(33, 21, 12, 64, 1, 6);
  const std::vector<std::vector<float>> rows = LogRows(24, 64, 2);
  std::vector<BeamLikelihood> beams;
  for (int k = 0; k < 24; ++k) beams.push_back(BeamLikelihood{0, k % 12, rows[k].data()});
  const MotionPlan plan = PlanMotion({0.2, 0.35, 0.1}, OdometryNoise{}, grid.geometry);
  for (bool float_partials : {false, true}) {
    std::vector<double> first;
    Belief first_belief;
    for (int run = 0; run < 3; ++run) {
      auto vk = MakeVulkan(grid, float_partials);
      vk->SetBelief(RandomBelief(grid, 1));
      std::vector<double> values;
      for (int step = 0; step < 3; ++step) {
        values.push_back(vk->ApplyBeams(beams).mass_kept);
        values.push_back(vk->ApplyMotion(plan).mass_kept);
        values.push_back(vk->Entropy());
      }
      if (run == 0) {
        first = values;
        first_belief = vk->GetBelief();
        continue;
      }
      CHECK(values == first);
      CHECK(std::memcmp(vk->GetBelief().data(), first_belief.data(),
                        grid.geometry.padded_size() * sizeof(float)) == 0);
    }
  }
}

TEST_CASE("Vulkan: edge cases match the reference") {
  AMLOC_SKIP_WITHOUT_VULKAN();
  const SyntheticGrid grid = MakeSyntheticGrid(20, 14, 6, 64, 1, 12);
  auto vk = MakeVulkan(grid, false);
  ReferenceBackend reference(grid.tables, grid.free_mask);
  const std::vector<std::vector<float>> rows = LogRows(3, 64, 4);
  const std::vector<BeamLikelihood> beams = {{0, 0, rows[0].data()}, {0, 2, rows[1].data()}};

  SECTION("identity plan and no beams change nothing") {
    const Belief belief = RandomBelief(grid, 2);
    vk->SetBelief(belief);
    MotionPlan identity;
    identity.identity = true;
    CHECK(vk->ApplyMotion(identity).mass_kept == 1.0);
    CHECK(vk->ApplyBeams({}).mass_kept == 1.0);
    CHECK(Nmse(vk->GetBelief(), belief) == 0.0);
  }
  SECTION("an empty belief dies on either update and stays empty") {
    vk->SetBelief(Belief(grid.geometry));
    CHECK(vk->ApplyBeams(beams).mass_kept == 0.0);
    CHECK(vk->ApplyMotion(PlanMotion({0, 0.3, 0}, OdometryNoise{}, grid.geometry)).mass_kept ==
          0.0);
    CHECK(vk->Normalize() == 0.0);
    CHECK(vk->Entropy() == 0.0);
    CHECK(TotalMass(vk->GetBelief()) == 0.0);
  }
  SECTION("likelihood zero wherever Bel > 0: mass 0, belief unchanged") {
    std::vector<float> impossible(64, -std::numeric_limits<float>::infinity());
    const Belief belief = SparseBelief(grid, 5, 3);
    vk->SetBelief(belief);
    reference.SetBelief(belief);
    const std::vector<BeamLikelihood> dead = {{0, 1, impossible.data()}};
    CHECK(vk->ApplyBeams(dead).mass_kept == 0.0);
    CHECK(reference.ApplyBeams(dead).mass_kept == 0.0);
    CHECK(Nmse(vk->GetBelief(), belief) == 0.0);
  }
  SECTION("products below 1e-30 are flushed to zero") {
    Belief belief(grid.geometry);
    belief.At(0, 3, 4) = 0.5f;
    belief.At(1, 5, 6) = 0.5f;
    std::vector<float> ll(64, 0.0f);
    // The second cell's likelihood is e^-80 times the first's: 0.5·e^-80 < 1e-30.
    const int bin_a = grid.tables->tables[0].BinAt(grid.geometry.Index(0, 3, 4));
    const int bin_b = grid.tables->tables[0].BinAt(grid.geometry.Index(1, 5, 6));
    REQUIRE(bin_a != bin_b);
    ll[bin_b] = -80.0f;
    vk->SetBelief(belief);
    const std::vector<BeamLikelihood> one = {{0, 0, ll.data()}};
    CheckClose(vk->ApplyBeams(one).mass_kept, 0.5, 1e-7, "mass kept");
    CHECK(vk->GetBelief().At(0, 3, 4) == 1.0f);
    CHECK(vk->GetBelief().At(1, 5, 6) == 0.0f);
  }
  SECTION("a cell without mass, its likelihood e^200 above the maximum, stays 0 (not NaN)") {
    Belief belief(grid.geometry);
    belief.At(0, 3, 4) = 1.0f;
    const int bin_a = grid.tables->tables[0].BinAt(grid.geometry.Index(0, 3, 4));
    std::vector<float> ll(64, 0.0f);
    ll[bin_a] = -200.0f;  // every other cell: exp(0 − (−200)) overflows to inf
    const std::vector<BeamLikelihood> one = {{0, 0, ll.data()}};
    vk->SetBelief(belief);
    reference.SetBelief(belief);
    CHECK(vk->ApplyBeams(one).mass_kept == Approx(1.0));
    CHECK(reference.ApplyBeams(one).mass_kept == Approx(1.0));
    CHECK(Nmse(vk->GetBelief(), belief) == 0.0);
    CHECK(Nmse(reference.GetBelief(), belief) == 0.0);
    CHECK(vk->Entropy() == 0.0);
  }
  REQUIRE(vk->status().ok());
}

TEST_CASE("Vulkan: the scheduler routes kVulkan, kAuto and AMLOC_NO_VULKAN") {
  AMLOC_SKIP_WITHOUT_VULKAN();
  const SyntheticGrid grid = MakeSyntheticGrid(24, 16, 8, 64, 1, 13);
  unsetenv("AMLOC_NO_VULKAN");
  BackendRequest request;
  request.kind = BackendKind::kVulkan;
  request.vulkan_allow_cpu_device = true;
  BackendChoice choice = CreateBackend(request, grid.tables, grid.free_mask);
  INFO(choice.name << " / " << choice.warning);
  CHECK(choice.kind == BackendKind::kVulkan);
  CHECK(choice.warning.empty());
  CHECK(choice.name.rfind("vulkan ", 0) == 0);
  CHECK(choice.name.size() > 7);  // names the device

  // auto keeps a small grid on the CPU, silently.
  request.kind = BackendKind::kAuto;
  choice = CreateBackend(request, grid.tables, grid.free_mask);
  CHECK(choice.kind == BackendKind::kCpu);
  CHECK(choice.warning.empty());
  CHECK(choice.name.rfind("cpu", 0) == 0);

  // The switch: Vulkan asked for, CPU given, with a warning.
  setenv("AMLOC_NO_VULKAN", "1", 1);
  request.kind = BackendKind::kVulkan;
  choice = CreateBackend(request, grid.tables, grid.free_mask);
  unsetenv("AMLOC_NO_VULKAN");
  CHECK(choice.kind == BackendKind::kCpu);
  CHECK(choice.warning.find("AMLOC_NO_VULKAN") != std::string::npos);

  // Without permission for CPU devices, a machine with only lavapipe falls back.
  const Result<std::vector<vulkan::PhysicalDeviceInfo>> devices = vulkan::ListPhysicalDevices();
  bool gpu = false;
  for (const auto& d : devices.value()) gpu = gpu || d.is_gpu();
  if (!gpu && !ReadBackendEnvironment().vulkan_allow_cpu) {
    request.vulkan_allow_cpu_device = false;
    choice = CreateBackend(request, grid.tables, grid.free_mask);
    CHECK(choice.kind == BackendKind::kCpu);
    CHECK(choice.warning.find("AMLOC_VULKAN_ALLOW_CPU") != std::string::npos);
  }
}

}  // namespace amloc::testing

namespace amloc::testing {

TEST_CASE("Vulkan: other workgroup shapes (specialization constants) give the same results") {
  AMLOC_SKIP_WITHOUT_VULKAN();
  // Rows longer than a workgroup (stride 304 > 64) and shorter ones (48 < 64).
  for (int nx : {300, 37}) {
    const SyntheticGrid grid = MakeSyntheticGrid(nx, 7, 6, 64, 1, 21);
    ReferenceBackend reference(grid.tables, grid.free_mask);
    const std::vector<std::vector<float>> rows = LogRows(4, 64, 5);
    std::vector<BeamLikelihood> beams;
    for (int k = 0; k < 4; ++k) beams.push_back(BeamLikelihood{0, k, rows[k].data()});
    const MotionPlan plan = PlanMotion({0.4, 0.5, -0.3}, OdometryNoise{}, grid.geometry);
    for (std::uint32_t wg : {32u, 64u}) {
      for (std::uint32_t items : {1u, 3u}) {
        vulkan::VulkanBackendOptions options;
        options.device.allow_cpu = true;
        options.workgroup_size = wg;
        options.items_per_thread = items;
        auto created = vulkan::VulkanBackend::Create(grid.tables, grid.free_mask, options);
        REQUIRE(created.ok());
        auto& vk = created.value();
        const Belief start = RandomBelief(grid, 4);
        vk->SetBelief(start);
        reference.SetBelief(start);
        CheckClose(vk->ApplyMotion(plan).mass_kept, reference.ApplyMotion(plan).mass_kept, 1e-5,
                   "motion mass");
        CheckClose(vk->ApplyBeams(beams).mass_kept, reference.ApplyBeams(beams).mass_kept, 1e-5,
                   "beams mass");
        CheckClose(vk->Entropy(), reference.Entropy(), 1e-6, "entropy");
        INFO("nx " << nx << " wg " << wg << " items " << items);
        CHECK(Nmse(vk->GetBelief(), reference.GetBelief()) < kMaxNmse);
      }
    }
  }
}

}  // namespace amloc::testing
