# Active navigation: P_occ exact vs mixture, value iteration on a wall with a gap,
# the choice of target in a symmetric map, the dynamic window, the re-plan rule,
# a short closed loop, the paired comparison of policies, the validation tally and
# the path figure.
amloc_add_test(nav_test
  SOURCES
    nav_test_world.cc
    occupancy_test.cc
    path_cost_test.cc
    decision_test.cc
    dynamic_window_test.cc
    navigate_test.cc
    navigation_assembly_test.cc
    validation_tally_test.cc
    nav_pictures_test.cc
    replan_rule_test.cc
    scan_information_test.cc
  LIBS amloc_test_support)
target_compile_definitions(nav_test PRIVATE AMLOC_MAPS_DIR="${PROJECT_SOURCE_DIR}/maps")
