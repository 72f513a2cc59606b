// A Vulkan backend with the CPU behind it: every operation runs on the device
// until one fails (a lost device, out of device memory, a failing driver); then
// the belief as it was before the failed operation is rebuilt on a CPU backend
// (VulkanBackend::RecoverInto: the host copy plus a replay of the few operations
// since), the failed operation runs again there, and the rest of the run stays on
// the CPU. The caller is told once through `warn`.
#ifndef AMLOC_ENGINE_VULKAN_FALLBACK_BACKEND_H_
#define AMLOC_ENGINE_VULKAN_FALLBACK_BACKEND_H_

#include <functional>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "engine/backend/filter_backend.h"
#include "engine/vulkan/vulkan_backend.h"

namespace amloc::vulkan {

class FallbackBackend : public ComputeBackend {
 public:
  using CpuFactory = std::function<std::unique_ptr<ComputeBackend>()>;
  using WarnFunction = std::function<void(const std::string&)>;

  // Runs on `vulkan`; on its first failure switches to make_cpu()'s backend and
  // calls `warn` (may be empty) with what failed.
  FallbackBackend(std::unique_ptr<VulkanBackend> vulkan, CpuFactory make_cpu, WarnFunction warn);

  bool Supports(BackendOp op) const override;
  // Returns the Vulkan backend's description, or the CPU's after a failure.
  std::string Describe() const override;
  void SetBelief(const Belief& belief) override;
  const Belief& GetBelief() override;
  UpdateResult ApplyMotion(const MotionPlan& plan) override;
  UpdateResult ApplyBeams(const std::vector<BeamLikelihood>& beams) override;
  double Normalize() override;
  double TotalMass() override;
  std::size_t ArgMax() override;
  double Entropy() override;
  std::vector<std::vector<double>> RangeHistograms(const RangeTable& table,
                                                   const std::vector<int>& offsets,
                                                   int num_bins) override;
  double ExhaustiveExpectedEntropy(const RangeTable& table, int offset,
                                   const std::vector<double>& likelihood, int num_bins) override;
  double MixUniform(double epsilon) override;

  // Returns whether the run moved to the CPU.
  bool fell_back() const { return cpu_ != nullptr; }

 private:
  // Runs `op` on the device; if the device failed (during it or before), on the CPU.
  template <typename Op>
  auto Run(const Op& op) -> decltype(op(std::declval<ComputeBackend&>()));
  // Moves the belief and the run to the CPU.
  void FallBack();

  std::unique_ptr<VulkanBackend> vulkan_;
  std::unique_ptr<ComputeBackend> cpu_;
  CpuFactory make_cpu_;
  WarnFunction warn_;
  std::string failed_device_;  // "vulkan <device>: <error>" after a failure
};

}  // namespace amloc::vulkan

#endif  // AMLOC_ENGINE_VULKAN_FALLBACK_BACKEND_H_
