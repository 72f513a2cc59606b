# What robots and controllers share (below both the simulator and active
# navigation): the robot's limits and velocity, the clearance map a controller
# perceives through, and the controller interface.
add_library(amloc_control
  clearance_map.cc
  controller.cc
  robot_spec.cc
)
target_link_libraries(amloc_control PUBLIC amloc_common amloc_maps amloc_sensor)
