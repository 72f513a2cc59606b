find_package(Catch2 2 REQUIRED)
include(Catch)

# One compiled Catch2 main shared by every test program (it is slow to compile).
add_library(amloc_catch_main STATIC catch_main.cc)
target_link_libraries(amloc_catch_main PUBLIC Catch2::Catch2)

# Folder of small real and hand-made inputs that tests read.
set(AMLOC_TEST_DATA_DIR ${CMAKE_CURRENT_SOURCE_DIR}/data)
# The real Intel Research Lab map and the head of its log, which the end-to-end tests run on.
set(AMLOC_INTEL_MAP ${PROJECT_SOURCE_DIR}/maps/intel/intel.yaml)
set(AMLOC_INTEL_LOG ${AMLOC_TEST_DATA_DIR}/intel_head.log.gz)

# amloc_add_test(NAME SOURCES … LIBS …): a Catch2 program whose test cases CTest lists.
function(amloc_add_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE amloc_catch_main ${ARG_LIBS})
  target_compile_definitions(${name} PRIVATE AMLOC_TEST_DATA_DIR="${AMLOC_TEST_DATA_DIR}")
  catch_discover_tests(${name} TEST_PREFIX "${name}: ")
endfunction()

# amloc_command_test(TEST_NAME WORK_DIR dir EXPECT zero|nonzero ARGS … [STDOUT regex…]
#                    [STDERR regex…] [STDERR_NOT regex]): runs the amloc program with
# ARGS in the emptied WORK_DIR and checks exit status and output (cli/run_amloc.cmake).
function(amloc_command_test test_name)
  cmake_parse_arguments(ARG "" "WORK_DIR;EXPECT;STDERR_NOT" "ARGS;STDOUT;STDERR" ${ARGN})
  string(REPLACE ";" "|" args "${ARG_ARGS}")
  set(defs -DAMLOC=$<TARGET_FILE:amloc> "-DARGS=${args}" -DEXPECT=${ARG_EXPECT}
      -DWORK_DIR=${ARG_WORK_DIR})
  foreach(stream STDOUT STDERR)
    set(i 1)
    foreach(regex ${ARG_${stream}})
      list(APPEND defs "-D${stream}_${i}=${regex}")
      math(EXPR i "${i} + 1")
    endforeach()
  endforeach()
  if(ARG_STDERR_NOT)
    list(APPEND defs "-DSTDERR_NOT=${ARG_STDERR_NOT}")
  endif()
  add_test(NAME "${test_name}" COMMAND ${CMAKE_COMMAND} ${defs} -P
           ${CMAKE_CURRENT_FUNCTION_LIST_DIR}/cli/run_amloc.cmake)
endfunction()

# Helpers shared by the test programs (amloc_test_support), then one folder of
# tests per part of the project.
add_subdirectory(support)
add_subdirectory(map)
add_subdirectory(log)
add_subdirectory(kernels)
add_subdirectory(io)
add_subdirectory(engine)
add_subdirectory(adaptive)
add_subdirectory(entropy)
add_subdirectory(nav)
add_subdirectory(cli)
add_subdirectory(vulkan)
add_subdirectory(sim)
add_subdirectory(net)
add_subdirectory(study)
add_subdirectory(slurm)
add_subdirectory(fuzz)
add_subdirectory(bad_inputs)
