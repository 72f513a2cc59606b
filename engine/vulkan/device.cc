#include "engine/vulkan/device.h"


#include "engine/vulkan/vk_status.h"

namespace amloc::vulkan {
namespace {

// Returns the instance for amloc's compute work.
VkResult CreateInstance(VkInstance* instance) {
  VkApplicationInfo app{VK_STRUCTURE_TYPE_APPLICATION_INFO};
  app.pApplicationName = "amloc";
  app.pEngineName = "amloc";
  app.apiVersion = VK_API_VERSION_1_1;
  VkInstanceCreateInfo info{VK_STRUCTURE_TYPE_INSTANCE_CREATE_INFO};
  info.pApplicationInfo = &app;
  return vkCreateInstance(&info, nullptr, instance);
}

// Returns the physical devices of `instance`.
std::vector<VkPhysicalDevice> PhysicalDevices(VkInstance instance) {
  std::uint32_t count = 0;
  if (vkEnumeratePhysicalDevices(instance, &count, nullptr) != VK_SUCCESS) return {};
  std::vector<VkPhysicalDevice> devices(count);
  if (vkEnumeratePhysicalDevices(instance, &count, devices.data()) != VK_SUCCESS) return {};
  devices.resize(count);
  return devices;
}

// Returns the first queue family with compute, or -1; sets *timestamp_bits.
int ComputeQueueFamily(VkPhysicalDevice device, std::uint32_t* timestamp_bits) {
  std::uint32_t count = 0;
  vkGetPhysicalDeviceQueueFamilyProperties(device, &count, nullptr);
  std::vector<VkQueueFamilyProperties> families(count);
  vkGetPhysicalDeviceQueueFamilyProperties(device, &count, families.data());
  // Prefer a compute-only family (async compute on discrete GPUs), else any.
  int best = -1;
  for (std::uint32_t i = 0; i < count; ++i) {
    if ((families[i].queueFlags & VK_QUEUE_COMPUTE_BIT) == 0) continue;
    const bool compute_only = (families[i].queueFlags & VK_QUEUE_GRAPHICS_BIT) == 0;
    if (best < 0 || compute_only) {
      best = static_cast<int>(i);
      if (timestamp_bits != nullptr) *timestamp_bits = families[i].timestampValidBits;
      if (compute_only) break;
    }
  }
  return best;
}

PhysicalDeviceInfo Describe(VkPhysicalDevice device) {
  VkPhysicalDeviceProperties properties;
  vkGetPhysicalDeviceProperties(device, &properties);
  VkPhysicalDeviceFeatures features;
  vkGetPhysicalDeviceFeatures(device, &features);
  PhysicalDeviceInfo info;
  info.name = properties.deviceName;
  info.type = properties.deviceType;
  info.has_compute_queue = ComputeQueueFamily(device, nullptr) >= 0;
  info.float64 = features.shaderFloat64 == VK_TRUE;
  return info;
}

// Returns the preference rank of a device type (lower is better).
int TypeRank(VkPhysicalDeviceType type) {
  switch (type) {
    case VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU:
      return 0;
    case VK_PHYSICAL_DEVICE_TYPE_INTEGRATED_GPU:
      return 1;
    case VK_PHYSICAL_DEVICE_TYPE_VIRTUAL_GPU:
      return 2;
    case VK_PHYSICAL_DEVICE_TYPE_CPU:
      return 4;
    default:
      return 3;
  }
}

}  // namespace

Result<std::vector<PhysicalDeviceInfo>> ListPhysicalDevices() {
  VkInstance instance = VK_NULL_HANDLE;
  const VkResult created = CreateInstance(&instance);
  if (created == VK_ERROR_INCOMPATIBLE_DRIVER || created == VK_ERROR_INITIALIZATION_FAILED) {
    return std::vector<PhysicalDeviceInfo>{};  // no driver at all
  }
  if (created != VK_SUCCESS) return VkError("vkCreateInstance", created);
  std::vector<PhysicalDeviceInfo> infos;
  for (VkPhysicalDevice device : PhysicalDevices(instance)) infos.push_back(Describe(device));
  vkDestroyInstance(instance, nullptr);
  return infos;
}

Result<std::shared_ptr<VulkanDevice>> VulkanDevice::Create(const VulkanDeviceOptions& options) {
  std::shared_ptr<VulkanDevice> self(new VulkanDevice());
  AMLOC_VK_RETURN_IF_ERROR(CreateInstance(&self->instance_), "vkCreateInstance");
  int best_rank = 1 << 30;
  std::string skipped;
  for (VkPhysicalDevice device : PhysicalDevices(self->instance_)) {
    const PhysicalDeviceInfo info = Describe(device);
    if (!info.has_compute_queue) continue;
    if (info.type == VK_PHYSICAL_DEVICE_TYPE_CPU && !options.allow_cpu) {
      skipped += (skipped.empty() ? "" : ", ") + info.name;
      continue;
    }
    const int rank = TypeRank(info.type);
    if (rank < best_rank) {
      best_rank = rank;
      self->physical_ = device;
    }
  }
  if (self->physical_ == VK_NULL_HANDLE) {
    std::string message = "vulkan: no usable device";
    if (!skipped.empty()) {
      message +=
          " (CPU implementation " + skipped + " skipped; set AMLOC_VULKAN_ALLOW_CPU=1 to use it)";
    }
    return MakeError(message);
  }
  vkGetPhysicalDeviceProperties(self->physical_, &self->properties_);
  vkGetPhysicalDeviceMemoryProperties(self->physical_, &self->memory_);
  VkPhysicalDeviceFeatures supported;
  vkGetPhysicalDeviceFeatures(self->physical_, &supported);
  self->float64_ = supported.shaderFloat64 == VK_TRUE;
  self->queue_family_ =
      static_cast<std::uint32_t>(ComputeQueueFamily(self->physical_, &self->timestamp_bits_));
  if (self->properties_.limits.timestampComputeAndGraphics == VK_FALSE) self->timestamp_bits_ = 0;

  const float priority = 1.0f;
  VkDeviceQueueCreateInfo queue{VK_STRUCTURE_TYPE_DEVICE_QUEUE_CREATE_INFO};
  queue.queueFamilyIndex = self->queue_family_;
  queue.queueCount = 1;
  queue.pQueuePriorities = &priority;
  VkPhysicalDeviceFeatures enabled{};
  enabled.shaderFloat64 = self->float64_ ? VK_TRUE : VK_FALSE;
  VkDeviceCreateInfo info{VK_STRUCTURE_TYPE_DEVICE_CREATE_INFO};
  info.queueCreateInfoCount = 1;
  info.pQueueCreateInfos = &queue;
  info.pEnabledFeatures = &enabled;
  AMLOC_VK_RETURN_IF_ERROR(vkCreateDevice(self->physical_, &info, nullptr, &self->device_),
                           "vkCreateDevice");
  vkGetDeviceQueue(self->device_, self->queue_family_, 0, &self->queue_);
  return self;
}

VulkanDevice::~VulkanDevice() {
  if (device_ != VK_NULL_HANDLE) {
    vkDeviceWaitIdle(device_);
    vkDestroyDevice(device_, nullptr);
  }
  if (instance_ != VK_NULL_HANDLE) vkDestroyInstance(instance_, nullptr);
}

bool VulkanDevice::is_gpu() const {
  return properties_.deviceType == VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU ||
         properties_.deviceType == VK_PHYSICAL_DEVICE_TYPE_INTEGRATED_GPU;
}

int VulkanDevice::FindMemoryType(std::uint32_t type_bits, VkMemoryPropertyFlags required,
                                 VkMemoryPropertyFlags preferred) const {
  int fallback = -1;
  for (std::uint32_t i = 0; i < memory_.memoryTypeCount; ++i) {
    if ((type_bits & (1u << i)) == 0) continue;
    const VkMemoryPropertyFlags flags = memory_.memoryTypes[i].propertyFlags;
    if ((flags & required) != required) continue;
    if ((flags & preferred) == preferred) return static_cast<int>(i);
    if (fallback < 0) fallback = static_cast<int>(i);
  }
  return fallback;
}

}  // namespace amloc::vulkan
