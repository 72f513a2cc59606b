#include "engine/filter/scheduler.h"

#include "engine/filter/cpu_backend.h"

namespace amloc {

Result<BackendKind> ParseBackendKind(const std::string& name) {
  if (name == "auto") return BackendKind::kAuto;
  if (name == "cpu") return BackendKind::kCpu;
  if (name == "vulkan") return BackendKind::kVulkan;
  return MakeError("", 0, "--backend", "expected auto, cpu or vulkan, got '" + name + "'");
}

BackendChoice CreateBackend(const BackendRequest& request,
                            std::shared_ptr<const RangeTableSet> tables,
                            const AlignedBuffer<std::uint8_t>& free_mask) {
  BackendChoice choice;
  if (request.kind == BackendKind::kVulkan) {
    choice.warning = "this build has no Vulkan backend; running on the CPU";
  }
  choice.backend = std::make_unique<CpuBackend>(std::move(tables), free_mask, request.threads);
  choice.name = choice.backend->Describe();
  return choice;
}

}  // namespace amloc
