add_library(amloc_filter
  bin_changes.cc
  cpu_backend.cc
  filter_backend.cc
  markov_filter.cc
  motion_model.cc
  pose_estimate.cc
  reference_backend.cc
  scheduler.cc
)
target_link_libraries(amloc_filter PUBLIC amloc_common amloc_maps amloc_sensor amloc_kernels TBB::tbb)
# The scheduling layer routes to the Vulkan backend when it is built.
if(AMLOC_WITH_VULKAN)
  target_link_libraries(amloc_filter PRIVATE amloc_vulkan)
  target_compile_definitions(amloc_filter PRIVATE AMLOC_HAVE_VULKAN=1)
endif()
