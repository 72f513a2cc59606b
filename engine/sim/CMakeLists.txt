# The robot simulator: differential drive, sonar ring or laser with realistic
# noise, noisy odometry, controllers, CARMEN log lines, and the live driver.
add_library(amloc_sim
  carmen_lines.cc
  clearance_map.cc
  controllers.cc
  range_sim.cc
  robot_commands.cc
  robot_simulator.cc
  sim_random.cc
  simulate_run.cc
)
target_link_libraries(amloc_sim PUBLIC amloc_common amloc_maps amloc_sensor amloc_net amloc_io)
