# The robot simulator: differential drive, sonar ring or laser with realistic
# noise, noisy odometry, controllers, remote commands, and its CARMEN log lines.
add_library(amloc_sim
  carmen_lines.cc
  controllers.cc
  random_pose.cc
  range_sim.cc
  robot_commands.cc
  robot_simulator.cc
  sim_log.cc
  sim_random.cc
)
target_link_libraries(amloc_sim PUBLIC amloc_control amloc_common amloc_maps amloc_sensor)
