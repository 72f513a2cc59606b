add_library(amloc_entropy
  beam_selector.cc
  entropy_scheduler.cc
  expected_entropy.cc
  gaussian_entropy.cc
  gaussian_mixture.cc
)
target_link_libraries(amloc_entropy PUBLIC amloc_filter)
