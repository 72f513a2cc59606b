add_library(amloc_filter
  cpu_backend.cc
  markov_filter.cc
  motion_model.cc
  pose_estimate.cc
  reference_backend.cc
  scheduler.cc
)
target_link_libraries(amloc_filter PUBLIC amloc_common amloc_maps amloc_sensor amloc_kernels TBB::tbb)
