# How well a run localized (first fix, convergence, errors within tolerance) and
# the statistics the studies report over runs and grids.
add_library(amloc_eval
  localization_metrics.cc
  statistics.cc
)
target_link_libraries(amloc_eval PUBLIC amloc_common)
