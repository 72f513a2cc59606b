# amloc_vulkan_bench: every filter shader timed with GPU timestamps (UseManualTime).
if(NOT TARGET amloc_vulkan)
  return()
endif()
add_executable(amloc_vulkan_bench vulkan_bench.cc)
target_link_libraries(amloc_vulkan_bench PRIVATE amloc_bench_world amloc_vulkan
                                                 benchmark::benchmark)
