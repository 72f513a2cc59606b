# The engine is split into small libraries by concept so each can be built and
# tested alone: common → maps, logs, io → sensor, filter → app.
add_library(amloc_common
  common/status.cc
  grid/grid_geometry.cc
  grid/belief.cc
)
target_include_directories(amloc_common PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(amloc_common PUBLIC Eigen3::Eigen)

add_subdirectory(map)
add_subdirectory(log)
add_subdirectory(io)
add_subdirectory(sensor)
add_subdirectory(vulkan)
add_subdirectory(filter)
add_subdirectory(entropy)
add_subdirectory(nav)
add_subdirectory(net)
add_subdirectory(sim)
add_subdirectory(app)
