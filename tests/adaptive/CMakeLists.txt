# The adaptive belief: its tiles against the dense grid operation by operation,
# and whole runs against the dense filter on the real Intel log.
amloc_add_test(adaptive_test
  SOURCES
    sparse_belief_test.cc
    adaptive_filter_test.cc
  LIBS amloc_test_support amloc_adaptive)
