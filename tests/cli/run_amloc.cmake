# Runs amloc once and checks its exit status and output (cmake -P script).
#
#   -DAMLOC=<program>       the amloc binary
#   -DARGS=a|b|c            its arguments, separated by '|'
#   -DEXPECT=zero|nonzero|N the exit status wanted (N: exactly that code)
#   -DSTDOUT_1=<regex> … -DSTDOUT_3   regexes stdout must match
#   -DSTDERR_1=<regex> … -DSTDERR_3   regexes stderr must match
#   -DSTDERR_NOT=<regex>    a regex stderr must not match
#   -DWORK_DIR=<dir>        emptied and created first (outputs go there)
cmake_minimum_required(VERSION 3.22)

if(NOT DEFINED AMLOC OR NOT DEFINED EXPECT)
  message(FATAL_ERROR "run_amloc.cmake needs -DAMLOC and -DEXPECT")
endif()
if(DEFINED WORK_DIR)
  file(REMOVE_RECURSE "${WORK_DIR}")
  file(MAKE_DIRECTORY "${WORK_DIR}")
endif()
string(REPLACE "|" ";" arg_list "${ARGS}")
execute_process(
  COMMAND "${AMLOC}" ${arg_list}
  RESULT_VARIABLE rc
  OUTPUT_VARIABLE out
  ERROR_VARIABLE err
  TIMEOUT 60)
set(report "amloc ${arg_list}\nexit: ${rc}\n--- stdout:\n${out}\n--- stderr:\n${err}")

if(EXPECT STREQUAL "zero" AND NOT rc EQUAL 0)
  message(FATAL_ERROR "expected exit status 0\n${report}")
endif()
if(EXPECT MATCHES "^[0-9]+$" AND NOT rc STREQUAL "${EXPECT}")
  message(FATAL_ERROR "expected exit status ${EXPECT}\n${report}")
endif()
if(EXPECT STREQUAL "nonzero")
  if(rc EQUAL 0 OR NOT rc MATCHES "^[0-9]+$")
    message(FATAL_ERROR "expected a non-zero exit status (not a crash)\n${report}")
  endif()
endif()
foreach(i 1 2 3)
  if(DEFINED STDOUT_${i} AND NOT out MATCHES "${STDOUT_${i}}")
    message(FATAL_ERROR "stdout does not match '${STDOUT_${i}}'\n${report}")
  endif()
  if(DEFINED STDERR_${i} AND NOT err MATCHES "${STDERR_${i}}")
    message(FATAL_ERROR "stderr does not match '${STDERR_${i}}'\n${report}")
  endif()
endforeach()
if(DEFINED STDERR_NOT AND err MATCHES "${STDERR_NOT}")
  message(FATAL_ERROR "stderr matches '${STDERR_NOT}'\n${report}")
endif()
