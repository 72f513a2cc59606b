#include "engine/vulkan/buffers.h"

#include "engine/vulkan/vk_status.h"

namespace amloc::vulkan {

Result<VulkanBuffer> VulkanBuffer::Create(const VulkanDevice& device, VkDeviceSize bytes,
                                          MemoryKind kind) {
  VulkanBuffer buffer;
  const VkDevice vk_device = device.handle();
  buffer.size_ = bytes;
  VkBufferCreateInfo info{VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO};
  info.size = bytes;
  info.usage = VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_SRC_BIT |
               VK_BUFFER_USAGE_TRANSFER_DST_BIT;
  info.sharingMode = VK_SHARING_MODE_EXCLUSIVE;
  AMLOC_VK_RETURN_IF_ERROR(
      vkCreateBuffer(vk_device, &info, nullptr, buffer.buffer_.Receive(vk_device)),
      "vkCreateBuffer");
  VkMemoryRequirements needs;
  vkGetBufferMemoryRequirements(vk_device, buffer.buffer_.get(), &needs);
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
  AMLOC_VK_RETURN_IF_ERROR(
      vkAllocateMemory(vk_device, &alloc, nullptr, buffer.memory_.Receive(vk_device)),
      "vkAllocateMemory (" + std::to_string(bytes) + " bytes)");
  AMLOC_VK_RETURN_IF_ERROR(
      vkBindBufferMemory(vk_device, buffer.buffer_.get(), buffer.memory_.get(), 0),
      "vkBindBufferMemory");
  if (host) {
    AMLOC_VK_RETURN_IF_ERROR(
        vkMapMemory(vk_device, buffer.memory_.get(), 0, VK_WHOLE_SIZE, 0, &buffer.mapped_),
        "vkMapMemory");
  }
  return buffer;
}

}  // namespace amloc::vulkan
