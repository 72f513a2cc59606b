// Compute pipelines: one descriptor-set layout shared by every filter shader (the
// bindings of shaders/common.glsl), a push-constant range as large as the largest
// struct of push_constants.h, SPIR-V from the embedded shaders, and
// specialization constants for the workgroup size, items per thread and bin width.
#ifndef AMLOC_ENGINE_VULKAN_PIPELINES_H_
#define AMLOC_ENGINE_VULKAN_PIPELINES_H_

#include <vulkan/vulkan.h>

#include <array>
#include <cstdint>
#include <string>

#include "engine/common/status.h"
#include "engine/vulkan/device.h"
#include "engine/vulkan/device_object.h"

namespace amloc::vulkan {

// The bindings of set 0 (shaders/common.glsl).
enum Binding : std::uint32_t {
  kBindSrc = 0,
  kBindDst = 1,
  kBindBytes = 2,
  kBindParams = 3,
  kBindPartials = 4,
  kBindMaxima = 5,
  kBindResult = 6,
  kBindingCount = 7,
};

// The buffers bound to each binding of one descriptor set.
using BindingBuffers = std::array<VkBuffer, kBindingCount>;

// Specialization constants (constant_id 0, 1, 2 in shaders/common.glsl; 3 in
// shaders/range_histogram.comp, ignored by the shaders without it).
struct SpecConstants {
  std::uint32_t workgroup_size = 256;  // power of two
  std::uint32_t items = 4;             // elements per thread
  std::uint32_t bin_bytes = 1;         // 1: uint8 range bins, 2: uint16
  std::uint32_t max_bins = 64;         // shared histogram size (range_histogram.comp)
};

// The descriptor-set layout, pipeline layout and descriptor pool of the backend.
class PipelineLayout {
 public:
  PipelineLayout() = default;
  // Returns the layout with a pool for up to `max_sets` descriptor sets.
  static Result<PipelineLayout> Create(VkDevice device, std::uint32_t max_sets);

  VkPipelineLayout handle() const { return layout_.get(); }
  // Returns a new descriptor set bound to `buffers` (whole buffers).
  Result<VkDescriptorSet> AllocateSet(const BindingBuffers& buffers);
  // Rebinds every binding of `set` to `buffers`.
  void WriteSet(VkDescriptorSet set, const BindingBuffers& buffers) const;

 private:
  VkDevice device_ = VK_NULL_HANDLE;
  // Destroyed in reverse: the pool, the pipeline layout, then the set layout.
  DeviceObject<VkDescriptorSetLayout, vkDestroyDescriptorSetLayout> set_layout_;
  DeviceObject<VkPipelineLayout, vkDestroyPipelineLayout> layout_;
  DeviceObject<VkDescriptorPool, vkDestroyDescriptorPool> pool_;
};

class ComputePipeline {
 public:
  ComputePipeline() = default;
  // Returns the pipeline of the embedded shader variant `name` (e.g. "sum_f64").
  static Result<ComputePipeline> Create(VkDevice device, const PipelineLayout& layout,
                                        const std::string& name, const SpecConstants& spec);

  VkPipeline handle() const { return pipeline_.get(); }
  VkPipelineLayout layout() const { return layout_; }
  const std::string& name() const { return name_; }

 private:
  DeviceObject<VkPipeline, vkDestroyPipeline> pipeline_;
  VkPipelineLayout layout_ = VK_NULL_HANDLE;  // the PipelineLayout's, not owned
  std::string name_;
};

}  // namespace amloc::vulkan

#endif  // AMLOC_ENGINE_VULKAN_PIPELINES_H_
