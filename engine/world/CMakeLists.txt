# The world every command builds once: map, grid, memory check, sensor model,
# and the filter on the backend the registry picks.
add_library(amloc_world
  memory_budget.cc
  world.cc
)
target_link_libraries(amloc_world PUBLIC amloc_filter amloc_registry amloc_logs amloc_maps amloc_sensor)
