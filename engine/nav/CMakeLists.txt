# Active navigation (paper §3.3): target points relative to the robot, their
# expected occupancy (eq. 7), costs by dynamic programming (eq. 8), the expected
# entropy after moving there and scanning, the choice of eq. 9, and the dynamic
# window approach that drives there.
add_library(amloc_nav
  active_navigator.cc
  decision_validation.cc
  dynamic_window.cc
  nav_pictures.cc
  occupancy.cc
  path_cost.cc
  replan_rule.cc
  scan_entropy.cc
  scan_information.cc
  window_controller.cc
)
target_link_libraries(amloc_nav PUBLIC amloc_entropy amloc_filter amloc_io amloc_control TBB::tbb)
