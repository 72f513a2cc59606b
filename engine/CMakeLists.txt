# The engine is split into small libraries by concept so each can be built and
# tested alone: common → maps, logs, io → sensor, filter → control → sim, nav → app.
add_library(amloc_common
  common/status.cc
  grid/grid_geometry.cc
  grid/belief.cc
  grid/belief_window.cc
)
target_include_directories(amloc_common PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(amloc_common PUBLIC Eigen3::Eigen)

add_subdirectory(control)
foreach(part map log io sensor vulkan filter entropy nav net sim app)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${part}/CMakeLists.txt)
    add_subdirectory(${part})
  endif()
endforeach()
