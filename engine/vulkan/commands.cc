#include "engine/vulkan/commands.h"


#include "engine/vulkan/vk_status.h"

namespace amloc::vulkan {
namespace {

// How long SubmitAndWait waits before it reports the device as hung (ns).
constexpr std::uint64_t kFenceTimeoutNs = 60ull * 1000 * 1000 * 1000;

}  // namespace

Result<CommandRecorder> CommandRecorder::Create(const VulkanDevice& device,
                                                std::uint32_t max_dispatches) {
  CommandRecorder self;
  self.device_ = device.handle();
  self.queue_ = device.queue();
  self.period_ns_ = device.timestamp_period_ns();
  VkCommandPoolCreateInfo pool{VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO};
  pool.flags = VK_COMMAND_POOL_CREATE_RESET_COMMAND_BUFFER_BIT;
  pool.queueFamilyIndex = device.queue_family();
  AMLOC_VK_RETURN_IF_ERROR(
      vkCreateCommandPool(self.device_, &pool, nullptr, self.pool_.Receive(self.device_)),
      "vkCreateCommandPool");
  VkCommandBufferAllocateInfo alloc{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
  alloc.commandPool = self.pool_.get();
  alloc.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
  alloc.commandBufferCount = 1;
  AMLOC_VK_RETURN_IF_ERROR(vkAllocateCommandBuffers(self.device_, &alloc, &self.commands_),
                           "vkAllocateCommandBuffers");
  VkFenceCreateInfo fence{VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
  AMLOC_VK_RETURN_IF_ERROR(
      vkCreateFence(self.device_, &fence, nullptr, self.fence_.Receive(self.device_)),
      "vkCreateFence");
  if (device.timestamps() && max_dispatches > 0) {
    VkQueryPoolCreateInfo query{VK_STRUCTURE_TYPE_QUERY_POOL_CREATE_INFO};
    query.queryType = VK_QUERY_TYPE_TIMESTAMP;
    query.queryCount = 2 * max_dispatches;
    AMLOC_VK_RETURN_IF_ERROR(
        vkCreateQueryPool(self.device_, &query, nullptr, self.query_pool_.Receive(self.device_)),
        "vkCreateQueryPool");
    self.max_queries_ = query.queryCount;
  }
  return self;
}

Status CommandRecorder::Begin() {
  AMLOC_VK_RETURN_IF_ERROR(vkResetCommandBuffer(commands_, 0), "vkResetCommandBuffer");
  VkCommandBufferBeginInfo begin{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
  begin.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
  AMLOC_VK_RETURN_IF_ERROR(vkBeginCommandBuffer(commands_, &begin), "vkBeginCommandBuffer");
  queries_used_ = 0;
  profiled_.clear();
  timings_.clear();
  if (profiling_) vkCmdResetQueryPool(commands_, query_pool_.get(), 0, max_queries_);
  return Status();
}

void CommandRecorder::Dispatch(const ComputePipeline& pipeline, VkDescriptorSet set,
                               const void* push, std::uint32_t push_bytes, std::uint32_t groups_x,
                               std::uint32_t groups_y) {
  const bool timed = profiling_ && queries_used_ + 2 <= max_queries_;
  if (timed) {
    vkCmdWriteTimestamp(commands_, VK_PIPELINE_STAGE_TOP_OF_PIPE_BIT, query_pool_.get(),
                        queries_used_);
  }
  vkCmdBindPipeline(commands_, VK_PIPELINE_BIND_POINT_COMPUTE, pipeline.handle());
  vkCmdBindDescriptorSets(commands_, VK_PIPELINE_BIND_POINT_COMPUTE, pipeline.layout(), 0, 1, &set,
                          0, nullptr);
  if (push_bytes > 0) {
    vkCmdPushConstants(commands_, pipeline.layout(), VK_SHADER_STAGE_COMPUTE_BIT, 0, push_bytes,
                       push);
  }
  vkCmdDispatch(commands_, groups_x, groups_y, 1);
  if (timed) {
    vkCmdWriteTimestamp(commands_, VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT, query_pool_.get(),
                        queries_used_ + 1);
    queries_used_ += 2;
    profiled_.push_back(pipeline.name());
  }
}

void CommandRecorder::Copy(VkBuffer src, VkDeviceSize src_offset, VkBuffer dst,
                           VkDeviceSize dst_offset, VkDeviceSize bytes) {
  const VkBufferCopy region{src_offset, dst_offset, bytes};
  vkCmdCopyBuffer(commands_, src, dst, 1, &region);
}

void CommandRecorder::Barrier() {
  VkMemoryBarrier barrier{VK_STRUCTURE_TYPE_MEMORY_BARRIER};
  barrier.srcAccessMask =
      VK_ACCESS_SHADER_WRITE_BIT | VK_ACCESS_TRANSFER_WRITE_BIT | VK_ACCESS_HOST_WRITE_BIT;
  barrier.dstAccessMask = VK_ACCESS_SHADER_READ_BIT | VK_ACCESS_SHADER_WRITE_BIT |
                          VK_ACCESS_TRANSFER_READ_BIT | VK_ACCESS_TRANSFER_WRITE_BIT |
                          VK_ACCESS_HOST_READ_BIT;
  vkCmdPipelineBarrier(commands_,
                       VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT | VK_PIPELINE_STAGE_TRANSFER_BIT |
                           VK_PIPELINE_STAGE_HOST_BIT,
                       VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT | VK_PIPELINE_STAGE_TRANSFER_BIT |
                           VK_PIPELINE_STAGE_HOST_BIT,
                       0, 1, &barrier, 0, nullptr, 0, nullptr);
}

Status CommandRecorder::SubmitAndWait() {
  AMLOC_VK_RETURN_IF_ERROR(vkEndCommandBuffer(commands_), "vkEndCommandBuffer");
  VkSubmitInfo submit{VK_STRUCTURE_TYPE_SUBMIT_INFO};
  submit.commandBufferCount = 1;
  submit.pCommandBuffers = &commands_;
  const VkFence fence = fence_.get();
  AMLOC_VK_RETURN_IF_ERROR(vkResetFences(device_, 1, &fence), "vkResetFences");
  AMLOC_VK_RETURN_IF_ERROR(vkQueueSubmit(queue_, 1, &submit, fence), "vkQueueSubmit");
  AMLOC_VK_RETURN_IF_ERROR(vkWaitForFences(device_, 1, &fence, VK_TRUE, kFenceTimeoutNs),
                           "vkWaitForFences");
  if (queries_used_ > 0) {
    std::vector<std::uint64_t> ticks(queries_used_);
    AMLOC_VK_RETURN_IF_ERROR(
        vkGetQueryPoolResults(
            device_, query_pool_.get(), 0, queries_used_, ticks.size() * sizeof(std::uint64_t),
            ticks.data(), sizeof(std::uint64_t), VK_QUERY_RESULT_64_BIT | VK_QUERY_RESULT_WAIT_BIT),
        "vkGetQueryPoolResults");
    for (std::size_t i = 0; i < profiled_.size(); ++i) {
      const double ns = static_cast<double>(ticks[2 * i + 1] - ticks[2 * i]) * period_ns_;
      timings_.push_back(DispatchTiming{profiled_[i], ns * 1e-6});
    }
  }
  return Status();
}

}  // namespace amloc::vulkan
