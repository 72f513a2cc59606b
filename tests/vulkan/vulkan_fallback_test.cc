// A Vulkan failure mid-run (injected: the Nth device submission reports a lost
// device after running) moves the run to the CPU from the belief before the failed
// operation: the poses are the CPU's throughout, and the caller is warned once.
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "engine/backend/cpu_backend.h"
#include "engine/filter/markov_filter.h"
#include "engine/backend/reference_backend.h"
#include "engine/registry/backend_registry.h"
#include "engine/vulkan/fallback_backend.h"
#include "tests/vulkan/vulkan_test_util.h"

namespace amloc::testing {

TEST_CASE("Vulkan: a failure mid-run continues on the CPU with the same poses") {
  AMLOC_SKIP_WITHOUT_VULKAN();
  const RoomWorld world = MakeRoomWorld(36);
  const OdometryIncrement moves[] = {
      {0.0, 0.4, 0.0}, {0.0, 0.4, 0.5}, {0.3, 0.35, 0.2}, {0.5, 0.3, 0.0}};
  // Submissions: 1 the uniform belief's upload, then per step the beams, the entropy,
  // the download for the estimate, the motion; 0 = no failure.
  for (int fail_at : {0, 1, 2, 3, 4, 5, 7, 10, 13}) {
    BackendRequest cpu_request;
    cpu_request.kind = BackendKind::kCpu;
    BackendRequest vk_request;
    vk_request.kind = BackendKind::kVulkan;
    vk_request.vulkan_allow_cpu_device = true;
    std::vector<std::string> warnings;
    vk_request.warn = [&](const std::string& text) { warnings.push_back(text); };
    setenv("AMLOC_VULKAN_FAIL_AT", std::to_string(fail_at).c_str(), 1);
    BackendChoice vk_choice = CreateBackend(vk_request, world.model->tables, world.grid_map->free);
    unsetenv("AMLOC_VULKAN_FAIL_AT");
    REQUIRE(vk_choice.kind == BackendKind::kVulkan);
    MarkovFilter cpu(world.grid_map, world.model,
                     CreateBackend(cpu_request, world.model->tables, world.grid_map->free).backend,
                     OdometryNoise{});
    MarkovFilter vk(world.grid_map, world.model, std::move(vk_choice.backend), OdometryNoise{});
    Pose2 truth{0.5, 0.4, 0.0};
    for (std::size_t step = 0; step < std::size(moves); ++step) {
      const std::vector<double> ranges = RoomReadings(world, truth);
      cpu.Correct(ranges);
      vk.Correct(ranges);
      const double h_cpu = cpu.Entropy(), h_vk = vk.Entropy();
      const PoseEstimate a = cpu.Estimate(), b = vk.Estimate();
      INFO("fail at " << fail_at << " step " << step << ": " << vk.backend().Describe());
      CHECK(a.cell_ix == b.cell_ix);
      CHECK(a.cell_iy == b.cell_iy);
      CHECK(a.cell_it == b.cell_it);
      CHECK(std::abs(a.pose.x - b.pose.x) < 1e-4);
      CHECK(std::abs(a.pose.y - b.pose.y) < 1e-4);
      CHECK(std::abs(h_cpu - h_vk) < 1e-4 * std::max(1.0, h_cpu));
      CHECK(Nmse(vk.belief(), cpu.belief()) < 1e-8);
      CHECK(std::abs(cpu.Predict(moves[step]) - vk.Predict(moves[step])) < 1e-5);
      truth = Compose(truth, Pose2{0, 0, moves[step].rot1});
      truth = Compose(truth, Pose2{moves[step].trans, 0, moves[step].rot2});
    }
    CHECK(Nmse(vk.belief(), cpu.belief()) < 1e-8);
    const std::string described = vk.backend().Describe();
    std::printf("fail at %2d: %s\n", fail_at, described.c_str());
    INFO("fail at " << fail_at << ": " << described);
    if (fail_at == 0) {
      CHECK(warnings.empty());
      CHECK(described.rfind("vulkan ", 0) == 0);
    } else {
      REQUIRE(warnings.size() == 1);
      CHECK(warnings[0].find("VK_ERROR_DEVICE_LOST") != std::string::npos);
      CHECK(warnings[0].find("continuing on the CPU") != std::string::npos);
      CHECK(described.rfind("cpu", 0) == 0);
      CHECK(described.find("after vulkan") != std::string::npos);
    }
  }
}

TEST_CASE("Vulkan: recovery replays the operations since the last download") {
  AMLOC_SKIP_WITHOUT_VULKAN();
  // No download between updates: the host copy is the belief set at the start (or
  // the download forced after kMaxJournal entries), the journal the rest.
  const SyntheticGrid grid = MakeSyntheticGrid(31, 19, 12, 64, 1, 43);
  std::mt19937 rng(47);
  std::uniform_real_distribution<double> ll(-3.0, 0.0);
  std::vector<std::vector<float>> rows(3, std::vector<float>(64));
  for (auto& row : rows) {
    for (float& v : row) v = static_cast<float>(ll(rng));
  }
  const std::vector<BeamLikelihood> beams = {
      {0, 0, rows[0].data()}, {0, 4, rows[1].data()}, {0, 9, rows[2].data()}};
  const MotionPlan plan = PlanMotion({0.1, 0.25, 0.2}, OdometryNoise{}, grid.geometry);
  // 1 upload, then 3 submissions per round (beams, motion, normalize) and one
  // download after every 16 journal entries.
  for (std::uint32_t fail_at : {2u, 9u, 17u, 18u, 23u}) {
    vulkan::VulkanBackendOptions options;
    options.device.allow_cpu = true;
    options.fail_at_submission = fail_at;
    auto created = vulkan::VulkanBackend::Create(grid.tables, grid.free_mask, options);
    REQUIRE(created.ok());
    int warned = 0;
    vulkan::FallbackBackend backend(
        std::move(created).value(),
        [&] { return std::make_unique<CpuBackend>(grid.tables, grid.free_mask, 1); },
        [&](const std::string&) { ++warned; });
    ReferenceBackend reference(grid.tables, grid.free_mask);
    const Belief start = RandomBelief(grid, 53);
    backend.SetBelief(start);
    reference.SetBelief(start);
    for (int round = 0; round < 9; ++round) {
      CHECK(std::abs(backend.ApplyBeams(beams).mass_kept - reference.ApplyBeams(beams).mass_kept) <
            1e-5);
      CHECK(std::abs(backend.ApplyMotion(plan).mass_kept - reference.ApplyMotion(plan).mass_kept) <
            1e-5);
      CHECK(std::abs(backend.Normalize() - reference.Normalize()) < 1e-5);
    }
    const double nmse = Nmse(backend.GetBelief(), reference.GetBelief());
    std::printf("recovery, fail at %2u: NMSE %.3g on %s\n", fail_at, nmse,
                backend.Describe().c_str());
    INFO("fail at " << fail_at);
    CHECK(backend.fell_back());
    CHECK(warned == 1);
    CHECK(nmse < 1e-8);
  }
}

}  // namespace amloc::testing
