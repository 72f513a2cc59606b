# Expected entropy three ways (exhaustive, exact, gaussian) and the scheduling
# layer: agreement on real sensor models and both backends, the mixture fit, and
# the active choice on a hand-built corridor.
amloc_add_test(entropy_test
  SOURCES
    entropy_test_util.cc
    expected_entropy_test.cc
    gaussian_test.cc
    active_choice_test.cc
    recorded_model_test.cc
  LIBS amloc_test_support)
