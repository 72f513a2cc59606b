#include "engine/vulkan/fallback_backend.h"

#include <utility>

namespace amloc::vulkan {

FallbackBackend::FallbackBackend(std::unique_ptr<VulkanBackend> vulkan, CpuFactory make_cpu,
                                 WarnFunction warn)
    : vulkan_(std::move(vulkan)), make_cpu_(std::move(make_cpu)), warn_(std::move(warn)) {}

template <typename Op>
auto FallbackBackend::Run(const Op& op) -> decltype(op(std::declval<ComputeBackend&>())) {
  if (!cpu_) {
    auto result = op(static_cast<ComputeBackend&>(*vulkan_));
    if (vulkan_->status().ok()) return result;
    FallBack();
  }
  return op(*cpu_);
}

void FallbackBackend::FallBack() {
  failed_device_ = "vulkan " + vulkan_->device_name() + ": " + vulkan_->status().error().message;
  cpu_ = make_cpu_();
  vulkan_->RecoverInto(*cpu_);
  vulkan_.reset();  // frees the device memory
  if (warn_) {
    warn_(failed_device_ + "; continuing on the CPU (" + cpu_->Describe() +
          ") from the belief before the failed operation");
  }
}

bool FallbackBackend::Supports(BackendOp op) const {
  return cpu_ ? cpu_->Supports(op) : vulkan_->Supports(op);
}

std::string FallbackBackend::Describe() const {
  if (!cpu_) return vulkan_->Describe();
  return cpu_->Describe() + " (after " + failed_device_ + ")";
}

void FallbackBackend::SetBelief(const Belief& belief) {
  Run([&](ComputeBackend& b) {
    b.SetBelief(belief);
    return 0;
  });
}

const Belief& FallbackBackend::GetBelief() {
  return *Run([](ComputeBackend& b) { return &b.GetBelief(); });
}

UpdateResult FallbackBackend::ApplyMotion(const MotionPlan& plan) {
  return Run([&](ComputeBackend& b) { return b.ApplyMotion(plan); });
}

UpdateResult FallbackBackend::ApplyBeams(const std::vector<BeamLikelihood>& beams) {
  return Run([&](ComputeBackend& b) { return b.ApplyBeams(beams); });
}

double FallbackBackend::Normalize() {
  return Run([](ComputeBackend& b) { return b.Normalize(); });
}

double FallbackBackend::TotalMass() {
  return Run([](ComputeBackend& b) { return b.TotalMass(); });
}

std::size_t FallbackBackend::ArgMax() {
  return Run([](ComputeBackend& b) { return b.ArgMax(); });
}

double FallbackBackend::Entropy() {
  return Run([](ComputeBackend& b) { return b.Entropy(); });
}

std::vector<std::vector<double>> FallbackBackend::RangeHistograms(const RangeTable& table,
                                                                  const std::vector<int>& offsets,
                                                                  int num_bins) {
  return Run([&](ComputeBackend& b) { return b.RangeHistograms(table, offsets, num_bins); });
}

double FallbackBackend::ExhaustiveExpectedEntropy(const RangeTable& table, int offset,
                                                  const std::vector<double>& likelihood,
                                                  int num_bins) {
  return Run([&](ComputeBackend& b) {
    return b.ExhaustiveExpectedEntropy(table, offset, likelihood, num_bins);
  });
}

double FallbackBackend::MixUniform(double epsilon) {
  return Run([&](ComputeBackend& b) { return b.MixUniform(epsilon); });
}

}  // namespace amloc::vulkan
