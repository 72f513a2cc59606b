// Storage buffers with their own device memory (RAII, move-only).
#ifndef AMLOC_ENGINE_VULKAN_BUFFERS_H_
#define AMLOC_ENGINE_VULKAN_BUFFERS_H_

#include <vulkan/vulkan.h>

#include <cstdint>

#include "engine/common/status.h"
#include "engine/vulkan/device.h"
#include "engine/vulkan/device_object.h"

namespace amloc::vulkan {

enum class MemoryKind {
  kDeviceLocal,  // the grids and tables: fastest for shaders, not mapped
  kHostVisible,  // staging, plans, results: mapped, host-coherent
};

class VulkanBuffer {
 public:
  VulkanBuffer() = default;
  // Returns a storage + transfer buffer of `bytes` (> 0) bytes of `kind` memory, or
  // an error (e.g. VK_ERROR_OUT_OF_DEVICE_MEMORY).
  static Result<VulkanBuffer> Create(const VulkanDevice& device, VkDeviceSize bytes,
                                     MemoryKind kind);

  VkBuffer handle() const { return buffer_.get(); }
  VkDeviceSize size() const { return size_; }
  // Returns the host address of a kHostVisible buffer (nullptr otherwise).
  void* mapped() const { return mapped_; }

 private:
  DeviceObject<VkDeviceMemory, vkFreeMemory> memory_;  // freeing unmaps it too
  DeviceObject<VkBuffer, vkDestroyBuffer> buffer_;     // destroyed before its memory
  VkDeviceSize size_ = 0;
  void* mapped_ = nullptr;
};

}  // namespace amloc::vulkan

#endif  // AMLOC_ENGINE_VULKAN_BUFFERS_H_
