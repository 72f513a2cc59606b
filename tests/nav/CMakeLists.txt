# Active navigation: P_occ exact vs mixture, value iteration on a wall with a gap,
# the choice of target in a symmetric map, the dynamic window, the re-plan rule,
# and a short closed loop.
amloc_add_test(nav_test
  SOURCES
    ${PROJECT_SOURCE_DIR}/tests/engine/engine_test_util.cc
    nav_test_world.cc
    occupancy_test.cc
    path_cost_test.cc
    decision_test.cc
    dynamic_window_test.cc
    navigate_test.cc
    replan_rule_test.cc
  LIBS amloc_app amloc_nav amloc_control amloc_sim amloc_entropy amloc_filter amloc_sensor amloc_maps)
target_compile_definitions(nav_test PRIVATE AMLOC_MAPS_DIR="${PROJECT_SOURCE_DIR}/maps")
