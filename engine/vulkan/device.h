// A Vulkan instance, physical device and logical device with one compute queue.
//
// Selection prefers a discrete GPU, then an integrated one, then a virtual one; CPU
// implementations (Mesa's lavapipe) are considered only when asked for, by
// VulkanDeviceOptions::allow_cpu.
#ifndef AMLOC_ENGINE_VULKAN_DEVICE_H_
#define AMLOC_ENGINE_VULKAN_DEVICE_H_

#include <vulkan/vulkan.h>

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "engine/common/status.h"

namespace amloc::vulkan {

struct VulkanDeviceOptions {
  bool allow_cpu = false;  // also accept a CPU implementation (lavapipe)
};

// What the loader reports about one physical device.
struct PhysicalDeviceInfo {
  std::string name;
  VkPhysicalDeviceType type = VK_PHYSICAL_DEVICE_TYPE_OTHER;
  bool has_compute_queue = false;
  bool float64 = false;
  // Returns whether the device is a real GPU (discrete or integrated).
  bool is_gpu() const {
    return type == VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU ||
           type == VK_PHYSICAL_DEVICE_TYPE_INTEGRATED_GPU;
  }
};

// Returns the physical devices of this machine (empty when there is no Vulkan
// loader/driver or no device), or an error when the instance cannot be created.
Result<std::vector<PhysicalDeviceInfo>> ListPhysicalDevices();

class VulkanDevice {
 public:
  // Returns the best device that `options` allows, or an error naming why none is.
  static Result<std::shared_ptr<VulkanDevice>> Create(const VulkanDeviceOptions& options);
  ~VulkanDevice();
  VulkanDevice(const VulkanDevice&) = delete;
  VulkanDevice& operator=(const VulkanDevice&) = delete;

  VkDevice handle() const { return device_; }
  VkPhysicalDevice physical() const { return physical_; }
  VkQueue queue() const { return queue_; }
  std::uint32_t queue_family() const { return queue_family_; }
  const VkPhysicalDeviceProperties& properties() const { return properties_; }
  // Returns the device's name as the driver reports it.
  std::string name() const { return properties_.deviceName; }
  // Returns whether shaders may use double arithmetic (shaderFloat64 enabled).
  bool float64() const { return float64_; }
  // Returns whether the device is a discrete or integrated GPU.
  bool is_gpu() const;
  // Returns whether the queue supports timestamps, and nanoseconds per tick.
  bool timestamps() const { return timestamp_bits_ > 0; }
  double timestamp_period_ns() const { return properties_.limits.timestampPeriod; }
  // Returns the largest storage-buffer binding in bytes.
  std::uint64_t max_storage_buffer_range() const {
    return properties_.limits.maxStorageBufferRange;
  }
  // Returns a memory type index with all `required` flags, preferring one that also
  // has `preferred`, among `type_bits`; -1 when there is none.
  int FindMemoryType(std::uint32_t type_bits, VkMemoryPropertyFlags required,
                     VkMemoryPropertyFlags preferred) const;

 private:
  VulkanDevice() = default;

  VkInstance instance_ = VK_NULL_HANDLE;
  VkPhysicalDevice physical_ = VK_NULL_HANDLE;
  VkDevice device_ = VK_NULL_HANDLE;
  VkQueue queue_ = VK_NULL_HANDLE;
  std::uint32_t queue_family_ = 0;
  std::uint32_t timestamp_bits_ = 0;
  bool float64_ = false;
  VkPhysicalDeviceProperties properties_{};
  VkPhysicalDeviceMemoryProperties memory_{};
};

}  // namespace amloc::vulkan

#endif  // AMLOC_ENGINE_VULKAN_DEVICE_H_
