# Highway kernels: foreach_target.h compiles each kernel file once per SIMD
# target and HWY_DYNAMIC_DISPATCH picks one at run time, so no -march is needed.
add_library(amloc_kernels
  belief_kernels.cc
  lookup_kernels.cc
  histogram_kernels.cc
  reference_kernels.cc
)
target_include_directories(amloc_kernels PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(amloc_kernels PUBLIC hwy::hwy)
