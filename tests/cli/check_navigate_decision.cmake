# The summaries say how the targets were chosen: `amloc navigate --summary` and
# `experiment active-navigation`'s summary.json carry the decision parameters the
# command line set (`decision`), not the defaults.
#
#   -DAMLOC=<program> -DMAP=<map yaml> -DWORK_DIR=<output folder>
cmake_minimum_required(VERSION 3.22)
include("${CMAKE_CURRENT_LIST_DIR}/check_util.cmake")

file(REMOVE_RECURSE "${WORK_DIR}")
file(MAKE_DIRECTORY "${WORK_DIR}")
set(decision --alpha 2.5 --scan-information map --unscented-points --rate-overhead 7)
run_amloc(navigate --map "${MAP}" --seed 1 --budget 2 --xy-res 0.2 --angles 36 --threads 2
          ${decision} --summary "${WORK_DIR}/navigate.json")
run_amloc(experiment active-navigation --map "${MAP}" --runs 1 --seed 1 --budget 2
          --xy-res 0.2 --angles 36 --threads 2 --policies lookahead ${decision}
          --out "${WORK_DIR}/experiment")
foreach(file navigate.json experiment/summary.json)
  file(READ "${WORK_DIR}/${file}" json)
  foreach(pair "alpha=2.5" "scan_information=map" "unscented_points=ON" "rate;overhead_s=7")
    string(REPLACE "=" ";" parts "${pair}")
    list(POP_BACK parts want)
    string(JSON got GET "${json}" decision ${parts})
    if(NOT got EQUAL want AND NOT got STREQUAL want)
      message(FATAL_ERROR "${file}: decision ${parts} is ${got}, expected ${want}")
    endif()
  endforeach()
endforeach()
