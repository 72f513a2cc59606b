# Studies over logs: resolution sweeps with memory refusals, log slicing and
# splicing, recovery by uniform mixing and the kidnapped robot on the Intel log,
# and the active-sensing replay, all on coarse grids.
amloc_add_test(study_test
  SOURCES
    ${PROJECT_SOURCE_DIR}/tests/engine/engine_test_util.cc
    recovery_test.cc
    study_test.cc
  LIBS amloc_app amloc_filter amloc_sensor amloc_maps)
