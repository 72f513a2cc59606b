# Reproducibility (cmake -P script): `amloc localize` on the same map, log and
# seed gives byte-identical poses CSV and final belief (.npy) with --threads 1,
# with --threads 2, and again with --threads 2.
#
#   -DAMLOC=<program> -DMAP=<map yaml> -DLOG=<log> -DWORK_DIR=<output folder>
cmake_minimum_required(VERSION 3.22)
include("${CMAKE_CURRENT_LIST_DIR}/../cli/check_util.cmake")

file(REMOVE_RECURSE "${WORK_DIR}")
file(MAKE_DIRECTORY "${WORK_DIR}")
foreach(run "t1" "t2" "t2_again")
  if(run STREQUAL "t1")
    set(threads 1)
  else()
    set(threads 2)
  endif()
  run_amloc(localize --map "${MAP}" --log "${LOG}" --xy-res 0.2 --angles 72 --sensor laser
            --beams 24 --threads ${threads} --max-steps 30 --poses "${WORK_DIR}/${run}.csv"
            --belief-out "${WORK_DIR}/${run}.npy" --quiet)
endforeach()
file(STRINGS "${WORK_DIR}/t1.csv" rows)
list(LENGTH rows n)
if(NOT n EQUAL 31)
  message(FATAL_ERROR "t1.csv has ${n} lines, expected a header and 30 rows")
endif()
foreach(other "t2" "t2_again")
  foreach(ext "csv" "npy")
    execute_process(COMMAND ${CMAKE_COMMAND} -E compare_files "${WORK_DIR}/t1.${ext}"
                            "${WORK_DIR}/${other}.${ext}" RESULT_VARIABLE differ)
    if(NOT differ EQUAL 0)
      message(FATAL_ERROR "t1.${ext} and ${other}.${ext} differ: results depend on the threads or the run")
    endif()
  endforeach()
endforeach()
message(STATUS "poses and belief identical over --threads 1, 2 and a second run")
