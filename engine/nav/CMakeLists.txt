# Active navigation (paper §3.3): target points relative to the robot, their
# expected occupancy (eq. 7), costs by dynamic programming (eq. 8), the expected
# entropy after moving there and scanning, and the choice of eq. 9.
add_library(amloc_nav
  active_navigator.cc
  nav_pictures.cc
  occupancy.cc
  path_cost.cc
  scan_entropy.cc
)
target_link_libraries(amloc_nav PUBLIC amloc_entropy amloc_filter amloc_io TBB::tbb)
