# What an adaptive `amloc localize` leaves behind, against the dense run on the
# same log: its --belief-out is a sparse file that `amloc entropy` ranks by the
# exact method and validates against the exhaustive sum, a dense run starts
# from it, and its pictures are the dense run's pixel for pixel.
#
#   -DAMLOC=<program> -DMAP=<map yaml> -DLOG=<log> -DWORK_DIR=<output folder>
cmake_minimum_required(VERSION 3.22)
include("${CMAKE_CURRENT_LIST_DIR}/check_util.cmake")

file(REMOVE_RECURSE "${WORK_DIR}")
file(MAKE_DIRECTORY "${WORK_DIR}")

foreach(representation dense adaptive)
  run_amloc(localize --map "${MAP}" --log "${LOG}" --xy-res 0.2 --angles 72 --max-steps 8
            --threads 2 --representation ${representation} --quiet
            --belief-out "${WORK_DIR}/${representation}.npy" --figures "${WORK_DIR}/${representation}")
endforeach()

file(READ "${WORK_DIR}/adaptive.json" sidecar)
json_require("${sidecar}" adaptive.json format tiles remainder remainder_cells tile_size shape)
string(JSON format GET "${sidecar}" format)
if(NOT format STREQUAL "amloc-sparse-belief")
  message(FATAL_ERROR "adaptive.json: format ${format}")
endif()

# The same pictures: at this size the picture grid is the grid itself.
file(GLOB pictures RELATIVE "${WORK_DIR}/dense" "${WORK_DIR}/dense/*.png")
list(LENGTH pictures count)
if(count LESS 6)
  message(FATAL_ERROR "only ${count} dense pictures")
endif()
foreach(picture ${pictures})
  file(SHA256 "${WORK_DIR}/dense/${picture}" want)
  file(SHA256 "${WORK_DIR}/adaptive/${picture}" got)
  if(NOT got STREQUAL want)
    message(FATAL_ERROR "${picture}: the adaptive picture differs from the dense one")
  endif()
endforeach()

# The exact method on the tiles, validated against the exhaustive sum on the
# dense array the sparse file stands for, and against the dense run's file.
run_amloc(entropy --map "${MAP}" --belief "${WORK_DIR}/adaptive.npy" --validate --threads 2
          --json "${WORK_DIR}/adaptive_entropy.json")
run_amloc(entropy --map "${MAP}" --belief "${WORK_DIR}/dense.npy" --threads 2
          --json "${WORK_DIR}/dense_entropy.json")
file(READ "${WORK_DIR}/adaptive_entropy.json" sparse)
file(READ "${WORK_DIR}/dense_entropy.json" dense)
string(JSON deviation GET "${sparse}" validation max_abs_deviation)
string(JSON agrees GET "${sparse}" validation best_agrees)
if(NOT deviation LESS 1e-6 OR NOT agrees)
  message(FATAL_ERROR "sparse exact against exhaustive: ${deviation} nats, best agrees ${agrees}")
endif()
string(JSON best_sparse GET "${sparse}" best)
string(JSON best_dense GET "${dense}" best)
if(NOT best_sparse EQUAL best_dense)
  message(FATAL_ERROR "best sensor: sparse ${best_sparse}, dense ${best_dense}")
endif()

# Only the exact method runs on a sparse belief; the refusal names the option.
execute_process(COMMAND "${AMLOC}" entropy --map "${MAP}" --belief "${WORK_DIR}/adaptive.npy"
                        --method gaussian
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err TIMEOUT 60)
if(rc EQUAL 0 OR NOT err MATCHES "adaptive\\.npy: --method: a sparse belief")
  message(FATAL_ERROR "expected a refusal of gaussian (${rc})\n${out}\n${err}")
endif()

# A dense run starts from the sparse belief.
run_amloc(localize --map "${MAP}" --log "${LOG}" --xy-res 0.2 --angles 72 --max-steps 2
          --threads 2 --representation dense --belief "${WORK_DIR}/adaptive.npy" --quiet)
message(STATUS "sparse exact against exhaustive: ${deviation} nats; best sensor ${best_sparse}")
