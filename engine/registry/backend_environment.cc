#include "engine/registry/backend_environment.h"

#include <strings.h>

#include <cstdlib>
#include <initializer_list>

namespace amloc {
namespace {

// Returns whether the environment variable `name` is set to something other than an "off" value.
bool EnvFlag(const char* name) {
  const char* value = std::getenv(name);
  if (value == nullptr) return false;
  for (const char* off : {"", "0", "false", "off", "no"}) {
    if (::strcasecmp(value, off) == 0) return false;
  }
  return true;
}

}  // namespace

BackendEnvironment ReadBackendEnvironment() {
  BackendEnvironment environment;
  environment.no_vulkan = EnvFlag("AMLOC_NO_VULKAN");
  environment.vulkan_allow_cpu = EnvFlag("AMLOC_VULKAN_ALLOW_CPU");
  if (const char* fail_at = std::getenv("AMLOC_VULKAN_FAIL_AT")) {
    environment.vulkan_fail_at = static_cast<std::uint32_t>(std::strtoul(fail_at, nullptr, 10));
  }
  return environment;
}

}  // namespace amloc
