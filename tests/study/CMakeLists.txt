# Studies over logs: resolution sweeps with memory refusals, log slicing and
# splicing, recovery by uniform mixing and the kidnapped robot on the Intel log,
# the active-sensing replay, and sharded experiments merged, all on coarse grids.
amloc_add_test(study_test
  SOURCES
    recovery_test.cc
    shard_test.cc
    gaussian_run_test.cc
    study_shard_test.cc
    study_test.cc
  LIBS amloc_test_support)
target_compile_definitions(study_test PRIVATE AMLOC_MAPS_DIR="${PROJECT_SOURCE_DIR}/maps")
