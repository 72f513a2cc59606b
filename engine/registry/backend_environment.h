// The environment variables amloc reads, all of them and only here:
//   AMLOC_NO_VULKAN=1         run on the CPU even where a Vulkan device is asked for;
//   AMLOC_VULKAN_ALLOW_CPU=1  let `vulkan` run on a CPU implementation of Vulkan
//                             (Mesa's lavapipe), for tests; `auto` never does;
//   AMLOC_VULKAN_FAIL_AT=N    make the Nth Vulkan submission fail, to test the
//                             mid-run fallback to the CPU.
// A value of "", "0", "false", "off" or "no" (any case) counts as unset.
#ifndef AMLOC_ENGINE_REGISTRY_BACKEND_ENVIRONMENT_H_
#define AMLOC_ENGINE_REGISTRY_BACKEND_ENVIRONMENT_H_

#include <cstdint>

namespace amloc {

struct BackendEnvironment {
  bool no_vulkan = false;
  bool vulkan_allow_cpu = false;
  std::uint32_t vulkan_fail_at = 0;  // 0 = never
};

// Returns the settings of the environment variables above, read now.
BackendEnvironment ReadBackendEnvironment();

}  // namespace amloc

#endif  // AMLOC_ENGINE_REGISTRY_BACKEND_ENVIRONMENT_H_
