# Helpers the test programs share: temporary folders and whole files, hand-built
# grids, beliefs and worlds, the CPU backends by name, and the Intel data setup.
add_library(amloc_test_support STATIC
  backends.cc
  belief_readers.cc
  belief_stats.cc
  files.cc
  grids.cc
  intel.cc
  temp_dir.cc
  worlds.cc
)
target_link_libraries(amloc_test_support PUBLIC Catch2::Catch2 amloc_app PRIVATE ZLIB::ZLIB)
target_compile_definitions(amloc_test_support PRIVATE AMLOC_INTEL_MAP="${AMLOC_INTEL_MAP}"
                                                      AMLOC_INTEL_LOG="${AMLOC_INTEL_LOG}")
