# amloc_bench: the filter's operations on the fast CPU backend beside the scalar
# reference backend, in one run, so their ratio is meaningful on a noisy machine.
add_library(amloc_bench_world STATIC bench_world.cc)
target_link_libraries(amloc_bench_world PUBLIC amloc_registry amloc_filter)

add_executable(amloc_bench filter_bench.cc kernels_bench.cc entropy_bench.cc navigation_bench.cc adaptive_bench.cc)
target_link_libraries(amloc_bench PRIVATE amloc_bench_world amloc_adaptive amloc_entropy amloc_nav amloc_kernels benchmark::benchmark_main)

add_subdirectory(vulkan)
