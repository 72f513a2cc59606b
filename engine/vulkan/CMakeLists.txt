# The Vulkan compute backend (built only with AMLOC_WITH_VULKAN; see the top level).
if(NOT AMLOC_WITH_VULKAN)
  return()
endif()

add_library(amloc_vulkan
  buffers.cc
  commands.cc
  device.cc
  fallback_backend.cc
  op_journal.cc
  pipelines.cc
  vk_status.cc
  vulkan_backend.cc
  vulkan_backend_init.cc
  vulkan_entropy.cc
)
# It implements engine/backend's ComputeBackend; the registry above creates it.
target_link_libraries(amloc_vulkan PUBLIC amloc_common amloc_sensor amloc_backend Vulkan::Vulkan
                                   PRIVATE amloc_shaders)
# Vulkan structs are initialised as {VK_STRUCTURE_TYPE_…} with the rest zero.
target_compile_options(amloc_vulkan PRIVATE -Wno-missing-field-initializers)
