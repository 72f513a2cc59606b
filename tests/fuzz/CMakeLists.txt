# libFuzzer targets for every parser (AMLOC_BUILD_FUZZERS=ON, clang only): one
# executable fuzz_NAME per target of fuzz_targets.h, seeded from
# tests/data/fuzz_corpus/NAME. .ci/fuzz.sh builds and runs them; docs/hardening.md
# has the commands. The whole project should then be compiled with
# -fsanitize=fuzzer-no-link,address,undefined so the engine is instrumented too.
# The targets themselves are always built: bad_inputs_test replays their corpus.
add_library(amloc_fuzz_targets STATIC fuzz_targets.cc)
target_link_libraries(amloc_fuzz_targets PUBLIC amloc_maps amloc_logs amloc_io amloc_sim)

if(NOT AMLOC_BUILD_FUZZERS)
  return()
endif()
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "AMLOC_BUILD_FUZZERS needs clang (libFuzzer), not ${CMAKE_CXX_COMPILER_ID}")
endif()

set(_amloc_fuzzers
  map_yaml:FuzzMapYaml image:FuzzImage wean_map:FuzzWeanMap carmen_line:FuzzCarmenLine
  wean_line:FuzzWeanLine log_file:FuzzLogFile npy:FuzzNpy belief:FuzzBelief
  robot_command:FuzzRobotCommand)
set(AMLOC_FUZZERS "" CACHE INTERNAL "")
foreach(entry ${_amloc_fuzzers})
  string(REPLACE ":" ";" parts ${entry})
  list(GET parts 0 name)
  list(GET parts 1 function)
  add_executable(fuzz_${name} fuzz_main.cc)
  target_compile_definitions(fuzz_${name} PRIVATE AMLOC_FUZZ_FUNCTION=${function})
  target_link_libraries(fuzz_${name} PRIVATE amloc_fuzz_targets)
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  list(APPEND AMLOC_FUZZERS fuzz_${name})
endforeach()
add_custom_target(amloc_fuzzers DEPENDS ${AMLOC_FUZZERS})
