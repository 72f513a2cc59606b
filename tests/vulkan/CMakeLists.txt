# Tests of the Vulkan backend; they run on any Vulkan device, Mesa's lavapipe
# (a CPU implementation) included, and skip only where none exists at all.
if(NOT TARGET amloc_vulkan)
  return()
endif()
amloc_add_test(vulkan_test
  SOURCES vulkan_backend_test.cc vulkan_entropy_test.cc vulkan_fallback_test.cc
          vulkan_filter_test.cc vulkan_test_util.cc
  LIBS amloc_vulkan amloc_registry amloc_entropy amloc_filter amloc_maps amloc_sensor
       amloc_test_support)
