// Command recording: one command buffer that records dispatches, copies and
// barriers, then is submitted and waited for. With profiling on, every dispatch
// is bracketed by GPU timestamps and its time is read back after the wait.
#ifndef AMLOC_ENGINE_VULKAN_COMMANDS_H_
#define AMLOC_ENGINE_VULKAN_COMMANDS_H_

#include <vulkan/vulkan.h>

#include <cstdint>
#include <string>
#include <vector>

#include "engine/common/status.h"
#include "engine/vulkan/device.h"
#include "engine/vulkan/device_object.h"
#include "engine/vulkan/pipelines.h"

namespace amloc::vulkan {

// The GPU time of one profiled dispatch.
struct DispatchTiming {
  std::string shader;  // pipeline name, e.g. "motion_theta_f64"
  double milliseconds = 0;
};

class CommandRecorder {
 public:
  CommandRecorder() = default;
  // Returns a recorder on `device`'s compute queue that can time up to
  // `max_dispatches` dispatches per submission.
  static Result<CommandRecorder> Create(const VulkanDevice& device, std::uint32_t max_dispatches);

  // Turns timestamps around each dispatch on or off (off where unsupported).
  void set_profiling(bool on) { profiling_ = on && query_pool_.get() != VK_NULL_HANDLE; }
  bool profiling() const { return profiling_; }

  // Starts recording a new submission.
  Status Begin();
  // Records `pipeline` over groups_x × groups_y workgroups with `set` and the push
  // constants `push` (`push_bytes` bytes).
  void Dispatch(const ComputePipeline& pipeline, VkDescriptorSet set, const void* push,
                std::uint32_t push_bytes, std::uint32_t groups_x, std::uint32_t groups_y);
  // Records a copy of `bytes` bytes between buffers.
  void Copy(VkBuffer src, VkDeviceSize src_offset, VkBuffer dst, VkDeviceSize dst_offset,
            VkDeviceSize bytes);
  // Makes every earlier shader or transfer write visible to every later shader,
  // transfer or host read.
  void Barrier();
  // Submits what was recorded and waits for it (device lost, timeouts → error);
  // then timings() holds this submission's profiled dispatches.
  Status SubmitAndWait();
  const std::vector<DispatchTiming>& timings() const { return timings_; }

 private:
  VkDevice device_ = VK_NULL_HANDLE;
  VkQueue queue_ = VK_NULL_HANDLE;
  // Destroyed in reverse: the query pool, the fence, then the pool (which frees commands_).
  DeviceObject<VkCommandPool, vkDestroyCommandPool> pool_;
  VkCommandBuffer commands_ = VK_NULL_HANDLE;
  DeviceObject<VkFence, vkDestroyFence> fence_;
  DeviceObject<VkQueryPool, vkDestroyQueryPool> query_pool_;
  std::uint32_t max_queries_ = 0;
  double period_ns_ = 1;
  bool profiling_ = false;
  std::uint32_t queries_used_ = 0;
  std::vector<std::string> profiled_;  // shader of each timestamp pair
  std::vector<DispatchTiming> timings_;
};

}  // namespace amloc::vulkan

#endif  // AMLOC_ENGINE_VULKAN_COMMANDS_H_
