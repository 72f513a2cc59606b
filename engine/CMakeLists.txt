# The engine is split into small libraries by concept so each can be built and
# tested alone: common → maps, logs, io → sensor, filter → control → sim, nav → app.
add_library(amloc_common
  common/status.cc
  grid/grid_geometry.cc
  grid/belief.cc
  grid/belief_window.cc
)
target_include_directories(amloc_common PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(amloc_common PUBLIC Eigen3::Eigen TBB::tbb)

# Lower layers first (docs/architecture.md); a missing folder is an error.
foreach(part map log io sensor backend vulkan registry filter world adaptive eval entropy control nav net sim app)
  add_subdirectory(${part})
endforeach()
