# `amloc localize` on the Intel log head writes a CSV row per update and a summary
# JSON with the documented fields (cmake -P script).
#
#   -DAMLOC=<program> -DMAP=<map yaml> -DLOG=<log> -DWORK_DIR=<output folder>
cmake_minimum_required(VERSION 3.22)
include("${CMAKE_CURRENT_LIST_DIR}/check_util.cmake")

file(REMOVE_RECURSE "${WORK_DIR}")
file(MAKE_DIRECTORY "${WORK_DIR}")
run_amloc(localize --map "${MAP}" --log "${LOG}" --xy-res 0.2 --angles 72 --sensor laser
          --beams 24 --threads 2 --poses "${WORK_DIR}/poses.csv"
          --summary "${WORK_DIR}/summary.json" --quiet)
if(NOT stdout MATCHES "updates 60 " OR NOT stdout MATCHES "first within tolerance at update")
  message(FATAL_ERROR "unexpected stdout:\n${stdout}")
endif()

# Without --sensor the sensor comes from the log's first scan, and the run says so.
run_amloc(localize --map "${MAP}" --log "${LOG}" --xy-res 0.4 --angles 36 --max-steps 2)
if(NOT stderr MATCHES "amloc: sensor: laser \\(the log's first scan; --sensor to choose\\)")
  message(FATAL_ERROR "no word of the sensor taken from the log:\n${stderr}")
endif()

file(STRINGS "${WORK_DIR}/poses.csv" rows)
list(LENGTH rows n)
list(GET rows 0 header)
if(NOT header STREQUAL "step,time_s,x_m,y_m,theta_rad,entropy,error_xy_m,error_theta_deg,mode_mass,readings_used,sensor")
  message(FATAL_ERROR "poses.csv header: ${header}")
endif()
if(NOT n EQUAL 61)
  message(FATAL_ERROR "poses.csv has ${n} lines, expected a header and 60 rows")
endif()
list(GET rows 60 last)
if(NOT last MATCHES "^60,")
  message(FATAL_ERROR "poses.csv last row: ${last}")
endif()

file(READ "${WORK_DIR}/summary.json" json)
json_require("${json}" summary.json steps final.x_m final.y_m final.theta_rad final.entropy
             first_within_step fraction_within_after_first converged_step error_final.xy_m
             error_final.theta_deg timing.total_s timing.per_update_ms grid.nx grid.ny
             grid.ntheta grid.xy_res_m grid.cells backend)
string(JSON steps GET "${json}" steps)
string(JSON first GET "${json}" first_within_step)
string(JSON ntheta GET "${json}" grid ntheta)
if(NOT steps EQUAL 60 OR NOT ntheta EQUAL 72 OR first GREATER 10)
  message(FATAL_ERROR "summary.json: steps ${steps}, ntheta ${ntheta}, first_within_step ${first}")
endif()
