# Studies over logs: resolution sweeps with memory refusals, log slicing and
# splicing, recovery by uniform mixing and the kidnapped robot on the Intel log,
# and the active-sensing replay, all on coarse grids.
amloc_add_test(study_test
  SOURCES
    recovery_test.cc
    study_test.cc
  LIBS amloc_test_support)
