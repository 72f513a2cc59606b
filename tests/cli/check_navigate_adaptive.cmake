# `amloc navigate --representation adaptive` drives the robot as the dense run
# does: on the office, from the same seed, the same path to the last digit, the
# same decisions, and the summary names the representation.
#
#   -DAMLOC=<program> -DMAP=<office map yaml> -DWORK_DIR=<output folder>
cmake_minimum_required(VERSION 3.22)
include("${CMAKE_CURRENT_LIST_DIR}/check_util.cmake")

file(REMOVE_RECURSE "${WORK_DIR}")
file(MAKE_DIRECTORY "${WORK_DIR}")
foreach(representation dense adaptive)
  run_amloc(navigate --map "${MAP}" --seed 1 --budget 40 --threads 2
            --representation ${representation} --path "${WORK_DIR}/${representation}_path.csv"
            --decisions "${WORK_DIR}/${representation}_decisions.csv"
            --summary "${WORK_DIR}/${representation}.json")
  file(READ "${WORK_DIR}/${representation}.json" summary)
  string(JSON named GET "${summary}" representation)
  string(JSON decisions GET "${summary}" decisions)
  if(NOT named STREQUAL representation OR decisions LESS 1)
    message(FATAL_ERROR "${representation}.json: representation ${named}, ${decisions} decisions")
  endif()
endforeach()
file(SHA256 "${WORK_DIR}/dense_path.csv" dense_path)
file(SHA256 "${WORK_DIR}/adaptive_path.csv" adaptive_path)
if(NOT dense_path STREQUAL adaptive_path)
  message(FATAL_ERROR "the adaptive run's path differs from the dense run's")
endif()
# The decisions' targets and E[H] (not their timings) are the same.
file(STRINGS "${WORK_DIR}/dense_decisions.csv" dense_rows)
file(STRINGS "${WORK_DIR}/adaptive_decisions.csv" adaptive_rows)
list(LENGTH dense_rows count)
list(LENGTH adaptive_rows adaptive_count)
if(NOT count EQUAL adaptive_count)
  message(FATAL_ERROR "${count} dense decision rows, ${adaptive_count} adaptive")
endif()
math(EXPR last "${count} - 1")
foreach(i RANGE ${last})
  list(GET dense_rows ${i} a)
  list(GET adaptive_rows ${i} b)
  # Drop the five timing columns (fit_ms … total_ms).
  string(REGEX REPLACE "(,[^,]*)(,[^,]*)(,[^,]*)(,[^,]*)(,[^,]*)$" "" a "${a}")
  string(REGEX REPLACE "(,[^,]*)(,[^,]*)(,[^,]*)(,[^,]*)(,[^,]*)$" "" b "${b}")
  if(NOT a STREQUAL b)
    message(FATAL_ERROR "decision row ${i}: dense ${a}, adaptive ${b}")
  endif()
endforeach()
message(STATUS "same path and ${count} decision rows on both representations")
