// Vulkan result codes as amloc error values.
#ifndef AMLOC_ENGINE_VULKAN_VK_STATUS_H_
#define AMLOC_ENGINE_VULKAN_VK_STATUS_H_

#include <vulkan/vulkan.h>

#include <string>

#include "engine/common/status.h"

namespace amloc::vulkan {

// Returns the name of a VkResult, e.g. "VK_ERROR_DEVICE_LOST".
const char* ResultName(VkResult result);

// Returns the error "vulkan: <what>: <result name>".
Error VkError(const std::string& what, VkResult result);

// Returns ok when `result` is VK_SUCCESS, else VkError(what, result).
inline Status Check(VkResult result, const std::string& what) {
  if (result == VK_SUCCESS) return Status();
  return VkError(what, result);
}

}  // namespace amloc::vulkan

// Evaluates a VkResult expression and returns its error from the enclosing
// function (which returns Status or Result<T>) when it is not VK_SUCCESS.
#define AMLOC_VK_RETURN_IF_ERROR(expr, what)                     \
  do {                                                           \
    const VkResult amloc_vk_result_ = (expr);                    \
    if (amloc_vk_result_ != VK_SUCCESS) {                        \
      return ::amloc::vulkan::VkError((what), amloc_vk_result_); \
    }                                                            \
  } while (0)

// Returns the error of a Status expression from the enclosing function.
#define AMLOC_RETURN_IF_ERROR(expr)                        \
  do {                                                     \
    ::amloc::Status amloc_status_ = (expr);                \
    if (!amloc_status_.ok()) return amloc_status_.error(); \
  } while (0)

#endif  // AMLOC_ENGINE_VULKAN_VK_STATUS_H_
