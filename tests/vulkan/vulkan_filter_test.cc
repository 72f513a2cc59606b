// End to end: MarkovFilter on a synthetic room with the Vulkan backend (chosen by
// the scheduling layer, lavapipe allowed) gives the CPU backend's poses.
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>

#include "engine/filter/markov_filter.h"
#include "engine/registry/backend_registry.h"
#include "tests/vulkan/vulkan_test_util.h"

namespace amloc::testing {

TEST_CASE("Vulkan: MarkovFilter on the Vulkan backend gives the CPU's poses") {
  const std::string reason = VulkanSkipReason();
  if (!reason.empty()) {
    WARN(reason);
    std::printf("%s\n", reason.c_str());
    return;
  }
  const RoomWorld world = MakeRoomWorld(36);
  const std::shared_ptr<const GridMap>& grid_map = world.grid_map;
  const std::shared_ptr<const SensorModel>& model = world.model;
  const SensorRig& rig = model->rig;
  const GridGeometry& g = grid_map->geometry;

  BackendRequest cpu_request;
  cpu_request.kind = BackendKind::kCpu;
  BackendRequest vk_request;
  vk_request.kind = BackendKind::kVulkan;
  vk_request.vulkan_allow_cpu_device = true;
  BackendChoice cpu_choice = CreateBackend(cpu_request, model->tables, grid_map->free);
  BackendChoice vk_choice = CreateBackend(vk_request, model->tables, grid_map->free);
  INFO(vk_choice.name << " / " << vk_choice.warning);
  REQUIRE(vk_choice.kind == BackendKind::kVulkan);
  CHECK(vk_choice.name.rfind("vulkan ", 0) == 0);
  std::printf("end to end: %s vs %s\n", vk_choice.name.c_str(), cpu_choice.name.c_str());
  MarkovFilter cpu(grid_map, model, std::move(cpu_choice.backend), OdometryNoise{});
  MarkovFilter vk(grid_map, model, std::move(vk_choice.backend), OdometryNoise{});

  // The robot drives a loop; readings are the expected ranges at its cell.
  Pose2 truth{0.5, 0.4, 0.0};
  const OdometryIncrement moves[] = {
      {0.0, 0.4, 0.0}, {0.0, 0.4, 0.5}, {0.3, 0.35, 0.2}, {0.5, 0.3, 0.0}, {0.0, 0.4, 0.0}};
  int step = 0;
  for (const OdometryIncrement& move : moves) {
    const int ix = g.ColumnOf(truth.x), iy = g.RowOf(truth.y), it = g.BinOf(truth.theta);
    REQUIRE(grid_map->IsFree(ix, iy));
    std::vector<double> ranges(rig.beams.size());
    for (std::size_t k = 0; k < ranges.size(); ++k) {
      ranges[k] =
          rig.binning.BinCenter(model->tables->ExpectedBin(static_cast<int>(k), it, iy, ix));
    }
    cpu.Correct(ranges);
    vk.Correct(ranges);
    const PoseEstimate a = cpu.Estimate(), b = vk.Estimate();
    const double nmse = Nmse(vk.belief(), cpu.belief());
    const double h_cpu = cpu.Entropy(), h_vk = vk.Entropy();
    std::printf("step %d: cpu (%.4f, %.4f, %.4f) vulkan (%.4f, %.4f, %.4f) NMSE %.3g H %.6f/%.6f\n",
                step, a.pose.x, a.pose.y, a.pose.theta, b.pose.x, b.pose.y, b.pose.theta, nmse,
                h_cpu, h_vk);
    INFO("step " << step);
    CHECK(a.cell_ix == b.cell_ix);
    CHECK(a.cell_iy == b.cell_iy);
    CHECK(a.cell_it == b.cell_it);
    CHECK(std::abs(a.pose.x - b.pose.x) < 1e-4);
    CHECK(std::abs(a.pose.y - b.pose.y) < 1e-4);
    CHECK(std::abs(WrapAngle(a.pose.theta - b.pose.theta)) < 1e-4);
    CHECK(nmse < 1e-8);
    CHECK(std::abs(h_cpu - h_vk) < 1e-4 * std::max(1.0, h_cpu));

    const double kept_cpu = cpu.Predict(move), kept_vk = vk.Predict(move);
    CHECK(std::abs(kept_cpu - kept_vk) < 1e-5);
    truth = Compose(truth, Pose2{0, 0, move.rot1});
    truth = Compose(truth, Pose2{move.trans, 0, move.rot2});
    ++step;
  }
  CHECK(cpu.resets() == vk.resets());
}

}  // namespace amloc::testing
