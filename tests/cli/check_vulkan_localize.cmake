# `amloc localize --backend vulkan` gives the poses of `--backend cpu` on the Intel
# log head, its summary's `backend` names the Vulkan device, and with a device
# failure injected mid-run (AMLOC_VULKAN_FAIL_AT) it warns, finishes on the CPU and
# still gives the CPU's poses (cmake -P script). Lavapipe is allowed
# (AMLOC_VULKAN_ALLOW_CPU=1); it prints "SKIP:" (a ctest skip) only where no Vulkan
# device exists at all.
#
#   -DAMLOC=<program> -DMAP=<map yaml> -DLOG=<log> -DWORK_DIR=<output folder>
cmake_minimum_required(VERSION 3.22)

file(REMOVE_RECURSE "${WORK_DIR}")
file(MAKE_DIRECTORY "${WORK_DIR}")

# Runs localize on `backend` with the environment `env` (NAME=value …) into
# WORK_DIR/<name>.csv and <name>.json; sets <name>_err and <name>_backend.
function(run_localize name backend)
  execute_process(
    COMMAND ${CMAKE_COMMAND} -E env AMLOC_VULKAN_ALLOW_CPU=1 ${ARGN}
            "${AMLOC}" localize --map "${MAP}" --log "${LOG}" --xy-res 0.4 --angles 36
            --sensor laser --beams 24 --threads 2 --max-steps 8 --backend ${backend}
            --poses "${WORK_DIR}/${name}.csv" --summary "${WORK_DIR}/${name}.json" --quiet
    RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err TIMEOUT 120)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "amloc localize --backend ${backend} failed (${rc})\n${out}\n${err}")
  endif()
  file(READ "${WORK_DIR}/${name}.json" json)
  string(JSON ran GET "${json}" backend)
  set(${name}_err "${err}" PARENT_SCOPE)
  set(${name}_backend "${ran}" PARENT_SCOPE)
endfunction()

# Fails unless the x, y, theta columns of two poses.csv agree within 2e-4.
function(compare_poses a b)
  file(STRINGS "${WORK_DIR}/${a}.csv" rows_a)
  file(STRINGS "${WORK_DIR}/${b}.csv" rows_b)
  list(LENGTH rows_a n_a)
  list(LENGTH rows_b n_b)
  if(NOT n_a EQUAL n_b OR n_a LESS 9)
    message(FATAL_ERROR "${a}.csv has ${n_a} lines, ${b}.csv ${n_b}")
  endif()
  math(EXPR last "${n_a} - 1")
  foreach(i RANGE 1 ${last})
    list(GET rows_a ${i} row_a)
    list(GET rows_b ${i} row_b)
    string(REPLACE "," ";" fields_a "${row_a}")
    string(REPLACE "," ";" fields_b "${row_b}")
    foreach(column 2 3 4)
      list(GET fields_a ${column} va)
      list(GET fields_b ${column} vb)
      # Fixed-point to integers of 1e-4 (x, y: 4 decimals; theta: 5, rounded down).
      string(REGEX REPLACE "^(-?[0-9]+)\\.([0-9][0-9][0-9][0-9]).*$" "\\1\\2" ia "${va}")
      string(REGEX REPLACE "^(-?[0-9]+)\\.([0-9][0-9][0-9][0-9]).*$" "\\1\\2" ib "${vb}")
      math(EXPR diff "${ia} - ${ib}")
      if(diff GREATER 2 OR diff LESS -2)
        message(FATAL_ERROR "update ${i}: ${a} ${row_a}\n vs ${b} ${row_b}")
      endif()
    endforeach()
  endforeach()
endfunction()

run_localize(cpu cpu)
run_localize(vulkan vulkan)
if(NOT vulkan_backend MATCHES "^vulkan ")
  if(vulkan_err MATCHES "vulkan: no usable device;|vkCreateInstance")
    message("SKIP: no Vulkan device on this machine (install mesa-vulkan-drivers)")
    return()
  endif()
  message(FATAL_ERROR "--backend vulkan ran on '${vulkan_backend}'\n${vulkan_err}")
endif()
if(NOT cpu_backend MATCHES "^cpu" OR vulkan_backend STREQUAL "vulkan ")
  message(FATAL_ERROR "backends: '${cpu_backend}' and '${vulkan_backend}'")
endif()
compare_poses(cpu vulkan)

run_localize(failed vulkan AMLOC_VULKAN_FAIL_AT=10)
if(NOT failed_err MATCHES "warning: vulkan [^\n]*VK_ERROR_DEVICE_LOST[^\n]*continuing on the CPU")
  message(FATAL_ERROR "no fallback warning:\n${failed_err}")
endif()
if(NOT failed_backend MATCHES "^cpu .*after vulkan ")
  message(FATAL_ERROR "after the failure the summary names '${failed_backend}'")
endif()
compare_poses(cpu failed)
message(STATUS "vulkan: ${vulkan_backend}")
