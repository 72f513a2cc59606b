#include "engine/vulkan/vk_status.h"

namespace amloc::vulkan {

const char* ResultName(VkResult result) {
  switch (result) {
#define AMLOC_CASE(name) \
  case name:             \
    return #name;
    AMLOC_CASE(VK_SUCCESS)
    AMLOC_CASE(VK_NOT_READY)
    AMLOC_CASE(VK_TIMEOUT)
    AMLOC_CASE(VK_INCOMPLETE)
    AMLOC_CASE(VK_ERROR_OUT_OF_HOST_MEMORY)
    AMLOC_CASE(VK_ERROR_OUT_OF_DEVICE_MEMORY)
    AMLOC_CASE(VK_ERROR_INITIALIZATION_FAILED)
    AMLOC_CASE(VK_ERROR_DEVICE_LOST)
    AMLOC_CASE(VK_ERROR_MEMORY_MAP_FAILED)
    AMLOC_CASE(VK_ERROR_LAYER_NOT_PRESENT)
    AMLOC_CASE(VK_ERROR_EXTENSION_NOT_PRESENT)
    AMLOC_CASE(VK_ERROR_FEATURE_NOT_PRESENT)
    AMLOC_CASE(VK_ERROR_INCOMPATIBLE_DRIVER)
    AMLOC_CASE(VK_ERROR_TOO_MANY_OBJECTS)
    AMLOC_CASE(VK_ERROR_FORMAT_NOT_SUPPORTED)
    AMLOC_CASE(VK_ERROR_FRAGMENTED_POOL)
    AMLOC_CASE(VK_ERROR_OUT_OF_POOL_MEMORY)
#undef AMLOC_CASE
    default:
      return "VK_ERROR_UNKNOWN";
  }
}

Error VkError(const std::string& what, VkResult result) {
  return MakeError("vulkan: " + what + ": " + ResultName(result) + " (" +
                   std::to_string(static_cast<int>(result)) + ")");
}

}  // namespace amloc::vulkan
