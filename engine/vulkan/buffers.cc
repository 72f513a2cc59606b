#include "engine/vulkan/buffers.h"

#include <utility>

#include "engine/vulkan/vk_status.h"

namespace amloc::vulkan {

Result<VulkanBuffer> VulkanBuffer::Create(const VulkanDevice& device, VkDeviceSize bytes,
                                          MemoryKind kind) {
  VulkanBuffer buffer;
  buffer.device_ = device.handle();
  buffer.size_ = bytes;
  VkBufferCreateInfo info{VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO};
  info.size = bytes;
  info.usage = VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_SRC_BIT |
               VK_BUFFER_USAGE_TRANSFER_DST_BIT;
  info.sharingMode = VK_SHARING_MODE_EXCLUSIVE;
  AMLOC_VK_RETURN_IF_ERROR(vkCreateBuffer(buffer.device_, &info, nullptr, &buffer.buffer_),
                           "vkCreateBuffer");
  VkMemoryRequirements needs;
  vkGetBufferMemoryRequirements(buffer.device_, buffer.buffer_, &needs);
  const bool host = kind == MemoryKind::kHostVisible;
  const VkMemoryPropertyFlags required =
      host ? VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT
           : VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT;
  const VkMemoryPropertyFlags preferred = host ? VK_MEMORY_PROPERTY_HOST_CACHED_BIT : 0;
  int type = device.FindMemoryType(needs.memoryTypeBits, required, preferred);
  if (type < 0 && !host) type = device.FindMemoryType(needs.memoryTypeBits, 0, 0);
  if (type < 0) return MakeError("vulkan: no memory type for a buffer");
  VkMemoryAllocateInfo alloc{VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO};
  alloc.allocationSize = needs.size;
  alloc.memoryTypeIndex = static_cast<std::uint32_t>(type);
  AMLOC_VK_RETURN_IF_ERROR(vkAllocateMemory(buffer.device_, &alloc, nullptr, &buffer.memory_),
                           "vkAllocateMemory (" + std::to_string(bytes) + " bytes)");
  AMLOC_VK_RETURN_IF_ERROR(vkBindBufferMemory(buffer.device_, buffer.buffer_, buffer.memory_, 0),
                           "vkBindBufferMemory");
  if (host) {
    AMLOC_VK_RETURN_IF_ERROR(
        vkMapMemory(buffer.device_, buffer.memory_, 0, VK_WHOLE_SIZE, 0, &buffer.mapped_),
        "vkMapMemory");
  }
  return buffer;
}

VulkanBuffer& VulkanBuffer::operator=(VulkanBuffer&& other) noexcept {
  if (this != &other) {
    Release();
    device_ = std::exchange(other.device_, VK_NULL_HANDLE);
    buffer_ = std::exchange(other.buffer_, VK_NULL_HANDLE);
    memory_ = std::exchange(other.memory_, VK_NULL_HANDLE);
    size_ = std::exchange(other.size_, 0);
    mapped_ = std::exchange(other.mapped_, nullptr);
  }
  return *this;
}

void VulkanBuffer::Release() {
  if (device_ == VK_NULL_HANDLE) return;
  if (buffer_ != VK_NULL_HANDLE) vkDestroyBuffer(device_, buffer_, nullptr);
  if (memory_ != VK_NULL_HANDLE) vkFreeMemory(device_, memory_, nullptr);  // unmaps too
  buffer_ = VK_NULL_HANDLE;
  memory_ = VK_NULL_HANDLE;
  mapped_ = nullptr;
  device_ = VK_NULL_HANDLE;
}

}  // namespace amloc::vulkan
