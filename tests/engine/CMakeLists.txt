# The filter engine: motion and sensor updates, backend agreement and determinism,
# the pose estimate, and localization end to end (in process) on the Intel log.
amloc_add_test(engine_test
  SOURCES
    motion_test.cc
    sensor_test.cc
    backend_test.cc
    pose_estimate_test.cc
    localize_test.cc
  LIBS amloc_test_support)
