# The backend registry: creates the backend a request asks for (CPU, or Vulkan
# where the build has it) and reads the environment variables, in one place.
add_library(amloc_registry
  backend_environment.cc
  backend_registry.cc
)
target_link_libraries(amloc_registry PUBLIC amloc_backend)
if(AMLOC_WITH_VULKAN)
  target_link_libraries(amloc_registry PRIVATE amloc_vulkan)
  target_compile_definitions(amloc_registry PRIVATE AMLOC_HAVE_VULKAN=1)
endif()
