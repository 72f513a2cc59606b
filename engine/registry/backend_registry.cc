#include "engine/registry/backend_registry.h"

#include "engine/backend/cpu_backend.h"
#include "engine/common/enum_names.h"

#ifdef AMLOC_HAVE_VULKAN
#include "engine/vulkan/device.h"
#include "engine/vulkan/fallback_backend.h"
#include "engine/vulkan/vulkan_backend.h"
#endif

namespace amloc {

#ifdef AMLOC_HAVE_VULKAN
namespace {

// Returns whether the machine has a real GPU with a Vulkan driver.
bool HasVulkanGpu() {
  Result<std::vector<vulkan::PhysicalDeviceInfo>> devices = vulkan::ListPhysicalDevices();
  if (!devices.ok()) return false;
  for (const vulkan::PhysicalDeviceInfo& device : devices.value()) {
    if (device.is_gpu() && device.has_compute_queue) return true;
  }
  return false;
}

}  // namespace
#endif

Result<BackendKind> ParseBackendKind(const std::string& name) {
  static constexpr EnumName<BackendKind> kBackendNames[] = {
      {BackendKind::kAuto, "auto"}, {BackendKind::kCpu, "cpu"}, {BackendKind::kVulkan, "vulkan"}};
  return ParseName(name, kBackendNames, "backend");
}

BackendChoice CreateBackend(const BackendRequest& request,
                            std::shared_ptr<const RangeTableSet> tables,
                            const AlignedBuffer<std::uint8_t>& free_mask,
                            const BackendEnvironment& environment) {
  BackendChoice choice;
  const bool vulkan_off = environment.no_vulkan;
  if (request.kind == BackendKind::kVulkan && vulkan_off) {
    choice.warning = "AMLOC_NO_VULKAN is set; running on the CPU";
  }
#ifdef AMLOC_HAVE_VULKAN
  const bool want_vulkan =
      !vulkan_off && (request.kind == BackendKind::kVulkan ||
                      (request.kind == BackendKind::kAuto &&
                       tables->geometry.cells() >= kVulkanAutoMinCells && HasVulkanGpu()));
  if (want_vulkan) {
    vulkan::VulkanBackendOptions options;
    options.device.allow_cpu =
        request.kind == BackendKind::kVulkan &&
        (request.vulkan_allow_cpu_device || environment.vulkan_allow_cpu);
    options.fail_at_submission = environment.vulkan_fail_at;
    Result<std::unique_ptr<vulkan::VulkanBackend>> backend =
        vulkan::VulkanBackend::Create(tables, free_mask, options);
    if (backend.ok()) {
      for (BackendOp op :
           {BackendOp::kMotion, BackendOp::kBeams, BackendOp::kNormalize, BackendOp::kEntropy}) {
        if (!backend.value()->Supports(op)) {
          backend = MakeError("vulkan: the backend lacks an operation the filter needs");
          break;
        }
      }
    }
    if (backend.ok()) {
      auto mask = std::make_shared<const AlignedBuffer<std::uint8_t>>(free_mask);
      const int threads = request.threads;
      choice.backend = std::make_unique<vulkan::FallbackBackend>(
          std::move(backend).value(),
          [tables, mask, threads] { return std::make_unique<CpuBackend>(tables, *mask, threads); },
          request.warn);
      choice.kind = BackendKind::kVulkan;
      choice.name = choice.backend->Describe();
      return choice;
    }
    choice.warning = backend.error().ToString() + "; running on the CPU";
  }
#else
  if (request.kind == BackendKind::kVulkan && !vulkan_off) {
    choice.warning = "this build has no Vulkan backend; running on the CPU";
  }
#endif
  choice.backend = std::make_unique<CpuBackend>(std::move(tables), free_mask, request.threads);
  choice.kind = BackendKind::kCpu;
  choice.name = choice.backend->Describe();
  return choice;
}

}  // namespace amloc
