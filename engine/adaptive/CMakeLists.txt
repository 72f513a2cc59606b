# The adaptive belief: a coarse dense level while the belief is spread, fine
# tiles where the mass is, and a uniform aggregate for the rest.
add_library(amloc_adaptive
  adaptive_filter.cc
  adaptive_world.cc
  coarse_map.cc
  sparse_belief.cc
  sparse_belief_conversion.cc
  tile_model.cc
)
target_link_libraries(amloc_adaptive PUBLIC amloc_world amloc_filter amloc_kernels amloc_io)
