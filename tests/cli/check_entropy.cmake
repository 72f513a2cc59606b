# `amloc entropy` on a belief that `amloc localize` leaves after one Intel scan:
# the JSON fields of every method, exact against the exhaustive validation, the
# laser rig from a log, and the refusal of a belief whose grid is not the map's
# (cmake -P script; no numpy needed).
#
#   -DAMLOC=<program> -DMAP=<map yaml> -DLOG=<log> -DOTHER_MAP=<another map yaml>
#   -DWORK_DIR=<output folder>
cmake_minimum_required(VERSION 3.22)
include("${CMAKE_CURRENT_LIST_DIR}/check_util.cmake")

file(REMOVE_RECURSE "${WORK_DIR}")
file(MAKE_DIRECTORY "${WORK_DIR}")

run_amloc(localize --map "${MAP}" --log "${LOG}" --xy-res 0.4 --angles 36 --sensor laser
          --beams 24 --max-steps 1 --threads 2 --belief-out "${WORK_DIR}/b.npy" --quiet)

# Checks the fields every report has; sets <prefix>_best and <prefix>_values.
function(check_report file method sensor count prefix)
  file(READ "${file}" json)
  json_require("${json}" "${file}" method prior_entropy sensors best time_ms backend sensor)
  string(JSON m GET "${json}" method)
  string(JSON s GET "${json}" sensor)
  string(JSON n LENGTH "${json}" sensors)
  string(JSON prior GET "${json}" prior_entropy)
  string(JSON best GET "${json}" best)
  string(JSON time_ms GET "${json}" time_ms)
  if(NOT m STREQUAL "${method}" OR NOT s STREQUAL "${sensor}" OR NOT n EQUAL ${count})
    message(FATAL_ERROR "${file}: method ${m}, sensor ${s}, ${n} sensors")
  endif()
  if(NOT prior GREATER 0 OR time_ms LESS 0)
    message(FATAL_ERROR "${file}: prior_entropy ${prior}, time_ms ${time_ms}")
  endif()
  # One entry per sensor in order; each E[H] at most the prior; best is the minimum.
  math(EXPR last "${n} - 1")
  set(values "")
  set(argmin -1)
  foreach(i RANGE ${last})
    string(JSON index GET "${json}" sensors ${i} index)
    string(JSON e GET "${json}" sensors ${i} expected_entropy)
    if(NOT index EQUAL ${i})
      message(FATAL_ERROR "${file}: sensors[${i}].index is ${index}")
    endif()
    if(e GREATER prior OR NOT e GREATER 0)
      message(FATAL_ERROR "${file}: sensor ${i} E[H] ${e} against prior ${prior}")
    endif()
    if(argmin EQUAL -1 OR e LESS min)
      set(argmin ${i})
      set(min ${e})
    endif()
    list(APPEND values "${e}")
  endforeach()
  if(NOT best EQUAL argmin)
    message(FATAL_ERROR "${file}: best ${best}, but the least E[H] is sensor ${argmin}")
  endif()
  set(${prefix}_best ${best} PARENT_SCOPE)
  set(${prefix}_values "${values}" PARENT_SCOPE)
  set(${prefix}_json "${json}" PARENT_SCOPE)
endfunction()

# exact, validated against exhaustive: agreement to 1e-9 relative, same best sensor.
run_amloc(entropy --map "${MAP}" --belief "${WORK_DIR}/b.npy" --method exact
          --validate --threads 2 --json "${WORK_DIR}/exact.json")
if(NOT stdout MATCHES "best sensor [0-9]+" OR NOT stdout MATCHES "against exhaustive")
  message(FATAL_ERROR "unexpected stdout:\n${stdout}")
endif()
check_report("${WORK_DIR}/exact.json" exact laser 24 exact)
json_require("${exact_json}" exact.json validation.reference validation.exhaustive
             validation.max_abs_deviation validation.max_rel_deviation validation.exhaustive_best
             validation.best_agrees validation.exhaustive_ms)
string(JSON rel GET "${exact_json}" validation max_rel_deviation)
string(JSON agrees GET "${exact_json}" validation best_agrees)
string(JSON reference_best GET "${exact_json}" validation exhaustive_best)
string(JSON reference_count LENGTH "${exact_json}" validation exhaustive)
if(NOT rel LESS 1e-9 OR NOT agrees OR NOT reference_best EQUAL exact_best OR NOT reference_count EQUAL 24)
  message(FATAL_ERROR "exact.json validation: max_rel_deviation ${rel}, best_agrees ${agrees}, "
                      "exhaustive_best ${reference_best} (best ${exact_best}), ${reference_count} values")
endif()

# exhaustive on its own gives the validation's values to the last digit (one
# fixed-order sum), and no validation block unless asked.
run_amloc(entropy --map "${MAP}" --belief "${WORK_DIR}/b.npy" --method exhaustive
          --threads 2 --json "${WORK_DIR}/exhaustive.json")
check_report("${WORK_DIR}/exhaustive.json" exhaustive laser 24 exhaustive)
string(JSON has_validation ERROR_VARIABLE none GET "${exhaustive_json}" validation)
if(NOT none)
  message(FATAL_ERROR "exhaustive.json has a validation block without --validate")
endif()
foreach(i RANGE 23)
  string(JSON want GET "${exact_json}" validation exhaustive ${i})
  list(GET exhaustive_values ${i} got)
  if(NOT got EQUAL want)
    message(FATAL_ERROR "sensor ${i}: exhaustive ${got}, the validation of exact says ${want}")
  endif()
endforeach()
if(NOT exhaustive_best EQUAL exact_best)
  message(FATAL_ERROR "best: exhaustive ${exhaustive_best}, exact ${exact_best}")
endif()

# gaussian: the same report with the mixture's check; where it distrusts the
# mixture the values are exact's, from the backend, and the report says why.
run_amloc(entropy --map "${MAP}" --belief "${WORK_DIR}/b.npy" --method gaussian
          --gaussian-threshold 0.05 --gaussian-components 4 --validate --threads 2
          --json "${WORK_DIR}/gaussian.json")
check_report("${WORK_DIR}/gaussian.json" gaussian laser 24 gaussian)
string(JSON backend GET "${gaussian_json}" backend)
string(JSON abs GET "${gaussian_json}" validation max_abs_deviation)
string(JSON coverage GET "${gaussian_json}" gaussian coverage)
string(JSON reason ERROR_VARIABLE trusted GET "${gaussian_json}" fell_back_to_exact)
if(trusted AND (NOT backend STREQUAL "host" OR abs GREATER 0.05))
  message(FATAL_ERROR "gaussian.json: trusted, backend ${backend}, max_abs_deviation ${abs}")
endif()
if(NOT trusted AND (backend STREQUAL "host" OR abs GREATER 1e-9))
  message(FATAL_ERROR "gaussian.json: fell back (${reason}), backend ${backend}, deviation ${abs}")
endif()
# --no-fallback: the paper's mixture as it is, on the host, whatever its check says.
run_amloc(entropy --map "${MAP}" --belief "${WORK_DIR}/b.npy" --method gaussian
          --gaussian-threshold 0.05 --gaussian-components 4 --validate --no-fallback
          --threads 2 --json "${WORK_DIR}/gaussian_raw.json")
file(READ "${WORK_DIR}/gaussian_raw.json" raw_json)
string(JSON backend GET "${raw_json}" backend)
string(JSON reason ERROR_VARIABLE trusted GET "${raw_json}" fell_back_to_exact)
if(NOT backend STREQUAL "host" OR NOT trusted)
  message(FATAL_ERROR "gaussian_raw.json: backend ${backend}, fell back: ${reason}")
endif()

# The laser rig from the log's first scan: 24 beams.
run_amloc(entropy --map "${MAP}" --belief "${WORK_DIR}/b.npy" --sensor laser --log "${LOG}"
          --beams 24 --method exact --threads 2 --json "${WORK_DIR}/laser.json")
check_report("${WORK_DIR}/laser.json" exact laser 24 laser)

# A sensor other than the one the belief was computed with is refused, both named.
execute_process(COMMAND "${AMLOC}" entropy --map "${MAP}" --belief "${WORK_DIR}/b.npy"
                        --sensor sonar --method exact
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err TIMEOUT 60)
if(rc EQUAL 0 OR NOT err MATCHES "b\\.json: --sensor: this run computes with sonar, the belief was computed with laser")
  message(FATAL_ERROR "expected a sensor refusal (${rc})\n${out}\n${err}")
endif()

# A belief over another map's grid is refused, naming the belief and the field.
execute_process(COMMAND "${AMLOC}" entropy --map "${OTHER_MAP}" --belief "${WORK_DIR}/b.npy"
                        --method exact --json "${WORK_DIR}/refused.json"
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err TIMEOUT 60)
if(rc EQUAL 0 OR NOT err MATCHES "amloc: error: [^\n]*b\\.npy[^\n]*: shape: belief grid [0-9]+ x [0-9]+ does not match"
   OR EXISTS "${WORK_DIR}/refused.json")
  message(FATAL_ERROR "expected a refusal (${rc})\n${out}\n${err}")
endif()
message(STATUS "exact best sensor ${exact_best}, max relative deviation from exhaustive ${rel}; "
               "gaussian best ${gaussian_best}, max deviation ${abs} nats")
