// One Vulkan object that belongs to a device, destroyed with `Destroy` when its
// owner goes (RAII, move-only): the owners' destructors and moves come for free.
#ifndef AMLOC_ENGINE_VULKAN_DEVICE_OBJECT_H_
#define AMLOC_ENGINE_VULKAN_DEVICE_OBJECT_H_

#include <vulkan/vulkan.h>

#include <utility>

namespace amloc::vulkan {

template <typename Handle, void (*Destroy)(VkDevice, Handle, const VkAllocationCallbacks*)>
class DeviceObject {
 public:
  DeviceObject() = default;
  ~DeviceObject() { Reset(); }
  DeviceObject(DeviceObject&& other) noexcept
      : device_(std::exchange(other.device_, VK_NULL_HANDLE)),
        handle_(std::exchange(other.handle_, VK_NULL_HANDLE)) {}
  DeviceObject& operator=(DeviceObject&& other) noexcept {
    if (this != &other) {
      Reset();
      device_ = std::exchange(other.device_, VK_NULL_HANDLE);
      handle_ = std::exchange(other.handle_, VK_NULL_HANDLE);
    }
    return *this;
  }
  DeviceObject(const DeviceObject&) = delete;
  DeviceObject& operator=(const DeviceObject&) = delete;

  Handle get() const { return handle_; }
  // Returns where a vkCreate… call of `device` writes the new object (the one
  // held before, if any, is destroyed first).
  Handle* Receive(VkDevice device) {
    Reset();
    device_ = device;
    return &handle_;
  }
  // Destroys the object, if any.
  void Reset() {
    if (handle_ != VK_NULL_HANDLE) Destroy(device_, handle_, nullptr);
    handle_ = VK_NULL_HANDLE;
    device_ = VK_NULL_HANDLE;
  }

 private:
  VkDevice device_ = VK_NULL_HANDLE;
  Handle handle_ = VK_NULL_HANDLE;
};

}  // namespace amloc::vulkan

#endif  // AMLOC_ENGINE_VULKAN_DEVICE_OBJECT_H_
