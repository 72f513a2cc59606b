# The compute backends' interfaces (filter_backend.h), the CPU backend on the
# Highway kernels, the scalar reference backend and the host loops both use.
add_library(amloc_backend
  bin_changes.cc
  cpu_backend.cc
  cpu_backend_entropy.cc
  host_belief_ops.cc
  reference_backend.cc
)
target_link_libraries(amloc_backend PUBLIC amloc_common amloc_sensor amloc_kernels TBB::tbb)
