// The backend registry: the one place that knows which compute backends exist
// (CPU always, Vulkan where the build has it), picks one for a request and
// reports what runs. Nothing below it sees a backend's headers.
#ifndef AMLOC_ENGINE_REGISTRY_BACKEND_REGISTRY_H_
#define AMLOC_ENGINE_REGISTRY_BACKEND_REGISTRY_H_

#include <cstddef>
#include <functional>
#include <memory>
#include <string>

#include "engine/backend/filter_backend.h"
#include "engine/common/aligned_buffer.h"
#include "engine/common/status.h"
#include "engine/registry/backend_environment.h"
#include "engine/sensor/range_table.h"

namespace amloc {

enum class BackendKind { kAuto, kCpu, kVulkan };

// Returns the kind named "auto", "cpu" or "vulkan", or an error at field "backend".
Result<BackendKind> ParseBackendKind(const std::string& name);

// Grids of at least this many cells gain from a GPU; `auto` keeps smaller ones on the CPU.
inline constexpr std::size_t kVulkanAutoMinCells = 1000000;

struct BackendRequest {
  BackendKind kind = BackendKind::kAuto;
  int threads = 0;  // 0 = all cores (CPU backend)
  // Lets kVulkan run on a CPU implementation of Vulkan (Mesa's lavapipe), as
  // AMLOC_VULKAN_ALLOW_CPU=1 does; for tests. `auto` never does.
  bool vulkan_allow_cpu_device = false;
  // Told when the Vulkan backend fails mid-run and the CPU takes over (may be empty).
  std::function<void(const std::string&)> warn;
};

struct BackendChoice {
  std::unique_ptr<ComputeBackend> backend;
  BackendKind kind = BackendKind::kCpu;  // what runs: kCpu or kVulkan
  std::string name;     // what runs, e.g. "cpu AVX3 x2 threads" or "vulkan <device> (…)"
  std::string warning;  // set when the request could not be met as asked
};

// Returns the backend for `request` over `tables` and `free_mask`, under the
// environment `environment` (backend_environment.h).
// kCpu: the CPU backend. kVulkan: the Vulkan backend on the best GPU; any Vulkan
// failure (a build without it, no device, out of device memory, a lost device
// while setting up) falls back to the CPU with a warning. kAuto: Vulkan only on a
// real (discrete or integrated) GPU and for grids of ≥ kVulkanAutoMinCells cells,
// else the CPU. A Vulkan failure later, mid-run, moves the run to the CPU from
// the belief before the failed operation and calls request.warn
// (vulkan/fallback_backend.h).
BackendChoice CreateBackend(const BackendRequest& request,
                            std::shared_ptr<const RangeTableSet> tables,
                            const AlignedBuffer<std::uint8_t>& free_mask,
                            const BackendEnvironment& environment = ReadBackendEnvironment());

}  // namespace amloc

#endif  // AMLOC_ENGINE_REGISTRY_BACKEND_REGISTRY_H_
