# Markov localization on the grid: the filter, its motion model and pose
# estimate. It computes in whichever backend it is handed (engine/backend).
add_library(amloc_filter
  markov_filter.cc
  motion_model.cc
  pose_estimate.cc
)
target_link_libraries(amloc_filter PUBLIC amloc_common amloc_maps amloc_sensor amloc_backend)
