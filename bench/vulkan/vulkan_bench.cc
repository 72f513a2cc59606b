// The Vulkan backend's shaders and operations, timed on the device with GPU
// timestamp queries (UseManualTime: the reported time is the GPU's, not the
// host's). Arguments are nx/ny/ntheta; items are cells, bytes the belief traffic.
//
// Runs on the best Vulkan device; where only a CPU implementation (lavapipe)
// exists it runs there, and its figures say nothing about a GPU.
#include <benchmark/benchmark.h>

#include <map>
#include <memory>
#include <string>
#include <tuple>
#include <vector>

#include "bench/bench_world.h"
#include "engine/vulkan/device.h"
#include "engine/vulkan/vulkan_backend.h"

namespace amloc::bench {

// kExact: the range histograms of every sensor (the exact expected entropy's
// device part); kExhaustive: the exhaustive sum for sensor 0.
enum class Op { kMotion, kBeams, kNormalize, kEntropy, kCycle, kExact, kExhaustive };

struct VulkanWorld {
  const BenchWorld* world = nullptr;
  std::unique_ptr<vulkan::VulkanBackend> backend;
  std::string error;
};

// Returns the cached backend (profiling on, uniform belief) for the state's grid.
VulkanWorld& GetVulkanWorld(const benchmark::State& state) {
  static std::map<std::tuple<int, int, int>, VulkanWorld> cache;
  const int nx = static_cast<int>(state.range(0)), ny = static_cast<int>(state.range(1)),
            nt = static_cast<int>(state.range(2));
  VulkanWorld& entry = cache[{nx, ny, nt}];
  if (entry.world != nullptr) return entry;
  entry.world = &GetBenchWorld(nx, ny, nt);
  vulkan::VulkanBackendOptions options;
  options.device.allow_cpu = true;  // a GPU wins the selection wherever there is one
  options.profile = true;
  Result<std::unique_ptr<vulkan::VulkanBackend>> backend = vulkan::VulkanBackend::Create(
      entry.world->model->tables, entry.world->grid_map->free, options);
  if (!backend.ok()) {
    entry.error = backend.error().ToString();
    return entry;
  }
  entry.backend = std::move(backend).value();
  entry.backend->SetBelief(
      UniformBelief(entry.world->grid_map->geometry, entry.world->grid_map->free.data()));
  static bool described = false;
  if (!described) benchmark::AddCustomContext("vulkan_device", entry.backend->Describe());
  described = true;
  return entry;
}

// Returns the GPU milliseconds of the last operation's dispatches whose shader
// name starts with `shader` ("" = all).
double ShaderMilliseconds(const vulkan::VulkanBackend& backend, const std::string& shader) {
  double ms = 0;
  for (const vulkan::DispatchTiming& t : backend.last_timings()) {
    if (t.shader.compare(0, shader.size(), shader) == 0) ms += t.milliseconds;
  }
  return ms;
}

// Runs `op` once and returns the GPU milliseconds of `shader` ("" = the whole op).
double RunOp(vulkan::VulkanBackend& backend, const BenchWorld& world, Op op,
             const std::string& shader) {
  static const MotionPlan* plan = nullptr;
  static std::map<const BenchWorld*, MotionPlan> plans;
  auto found = plans.find(&world);
  if (found == plans.end()) {
    found =
        plans
            .emplace(&world, PlanMotion(IncrementBetween(Pose2{0, 0, 0}, Pose2{0.3, 0.02, 0.087}),
                                        OdometryNoise{}, world.grid_map->geometry))
            .first;
  }
  plan = &found->second;
  switch (op) {
    case Op::kMotion:
      // Repeated alone, each motion first applies the renormalisation the one before
      // left to the scan (a `scale` pass); in kCycle the scan takes it over.
      backend.ApplyMotion(*plan);
      return ShaderMilliseconds(backend, shader);
    case Op::kBeams:
      backend.ApplyBeams(world.ScanLikelihoods());
      return ShaderMilliseconds(backend, shader);
    case Op::kNormalize:
      backend.Normalize();
      return ShaderMilliseconds(backend, shader);
    case Op::kEntropy:
      backend.Entropy();
      return ShaderMilliseconds(backend, shader);
    case Op::kExact: {
      // The sensors of each table in one call, as the entropy scheduler groups them.
      const RangeTableSet& tables = *world.model->tables;
      const int bins = world.model->likelihood.num_bins();
      double ms = 0;
      for (std::size_t t = 0; t < tables.tables.size(); ++t) {
        std::vector<int> offsets;
        for (std::size_t k = 0; k < tables.beam_table.size(); ++k) {
          if (tables.beam_table[k] == static_cast<int>(t)) offsets.push_back(tables.beam_offset[k]);
        }
        if (offsets.empty()) continue;
        benchmark::DoNotOptimize(backend.RangeHistograms(tables.tables[t], offsets, bins));
        ms += ShaderMilliseconds(backend, shader);
      }
      return ms;
    }
    case Op::kExhaustive: {
      const RangeTableSet& tables = *world.model->tables;
      benchmark::DoNotOptimize(backend.ExhaustiveExpectedEntropy(
          tables.tables[tables.beam_table[0]], tables.beam_offset[0],
          world.model->likelihood.probabilities(), world.model->likelihood.num_bins()));
      return ShaderMilliseconds(backend, shader);
    }
    case Op::kCycle: {
      double ms = RunOp(backend, world, Op::kMotion, "");
      ms += RunOp(backend, world, Op::kBeams, "");
      return ms + RunOp(backend, world, Op::kEntropy, "");
    }
  }
  return 0;
}

void VulkanOp(benchmark::State& state, Op op, std::string shader) {
  VulkanWorld& vw = GetVulkanWorld(state);
  if (!vw.backend) {
    state.SkipWithError(("no Vulkan backend: " + vw.error).c_str());
    return;
  }
  for (auto _ : state) {
    const double ms = RunOp(*vw.backend, *vw.world, op, shader);
    state.SetIterationTime(ms * 1e-3);
  }
  if (!vw.backend->status().ok()) {
    state.SkipWithError(vw.backend->status().error().ToString().c_str());
    return;
  }
  const double cells = static_cast<double>(vw.world->grid_map->geometry.cells());
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * cells));
  state.SetBytesProcessed(
      static_cast<std::int64_t>(state.iterations() * cells * 2 * sizeof(float)));
  state.counters["cells"] = cells;
}

}  // namespace amloc::bench

// Registers every benchmark. On a CPU implementation of Vulkan (no GPU) each runs
// a fixed 2 iterations: a per-shader time is a small part of its operation, so
// timing by manual time alone would repeat the operation thousands of times.
int main(int argc, char** argv) {
  using amloc::bench::Op;
  using amloc::bench::VulkanOp;
  bool gpu = false;
  const amloc::Result<std::vector<amloc::vulkan::PhysicalDeviceInfo>> devices =
      amloc::vulkan::ListPhysicalDevices();
  if (devices.ok()) {
    for (const auto& device : devices.value()) gpu = gpu || device.is_gpu();
  }
  const struct {
    const char* name;
    Op op;
    const char* shader;
  } cases[] = {
      // Whole operations (all their dispatches) and a filter cycle.
      {"motion", Op::kMotion, ""},
      {"beams24", Op::kBeams, ""},
      {"normalize", Op::kNormalize, ""},
      {"entropy", Op::kEntropy, ""},
      {"cycle_motion_beams_entropy", Op::kCycle, ""},
      // Each shader alone, inside the operation that runs it.
      {"shader_motion_y", Op::kMotion, "motion_y"},
      {"shader_motion_x", Op::kMotion, "motion_x"},
      {"shader_motion_theta", Op::kMotion, "motion_theta"},
      {"shader_reduce_sum", Op::kMotion, "reduce_sum"},
      {"shader_scale", Op::kMotion, "scale"},
      {"shader_beam_loglik_24", Op::kBeams, "beam_loglik"},
      {"shader_reduce_max", Op::kBeams, "reduce_max"},
      {"shader_beam_apply", Op::kBeams, "beam_apply"},
      {"shader_sum", Op::kNormalize, "sum"},
      {"shader_entropy", Op::kEntropy, "entropy"},
      // Expected entropy: the exact method's histograms of all sensors (24 on the
      // sonar ring) and the exhaustive sum of one sensor, whole and by shader.
      {"exact_histograms_all_sensors", Op::kExact, ""},
      {"shader_range_histogram", Op::kExact, "range_histogram"},
      {"shader_histogram_reduce", Op::kExact, "histogram_reduce"},
      {"exhaustive_1sensor", Op::kExhaustive, ""},
      {"shader_exhaustive_entropy", Op::kExhaustive, "exhaustive_entropy"},
      {"shader_reduce_rows", Op::kExhaustive, "reduce_rows"},
  };
  for (const auto& c : cases) {
    const Op op = c.op;
    const std::string shader = c.shader;
    auto* b = benchmark::RegisterBenchmark(
        (std::string("VulkanOp/") + c.name).c_str(),
        [op, shader](benchmark::State& state) { VulkanOp(state, op, shader); });
    b->Args({100, 100, 360})->Args({200, 200, 360})->ArgNames({"nx", "ny", "ntheta"});
    b->UseManualTime()->Unit(benchmark::kMillisecond);
    if (!gpu) b->Iterations(2);
  }
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
