# `amloc navigate --validate` in the office from a corridor start: the summary's
# `validation` block (the sampled full-grid E_a[H] beside the mixture's at every
# decision) has its fields, and they are sane (cmake -P script).
#
#   -DAMLOC=<program> -DMAP=<map yaml> -DWORK_DIR=<output folder>
cmake_minimum_required(VERSION 3.22)
include("${CMAKE_CURRENT_LIST_DIR}/check_util.cmake")

file(REMOVE_RECURSE "${WORK_DIR}")
file(MAKE_DIRECTORY "${WORK_DIR}")
set(summary "${WORK_DIR}/summary.json")
run_amloc(navigate --map "${MAP}" --start 12,5.15,0 --seed 3 --budget 6 --xy-res 0.2 --angles 36
          --threads 2 --validate --validate-targets 3 --validate-samples 8 --summary "${summary}")
if(NOT stdout MATCHES "validation: [0-9]+ decisions")
  message(FATAL_ERROR "no validation line in\n${stdout}")
endif()

file(READ "${summary}" json)
foreach(field "decisions" "targets_compared" "samples_per_target" "max_abs_deviation"
              "mean_deviation"
              "max_deviation_standard_error" "chosen_agrees" "agreement_rate" "time_ms"
              "mean_abs_deviation" "chosen_in_best_two" "best_two_rate" "per_decision")
  string(JSON value ERROR_VARIABLE missing GET "${json}" validation ${field})
  if(missing)
    message(FATAL_ERROR "${summary} lacks validation.${field}: ${missing}")
  endif()
  set(${field} "${value}")
endforeach()
string(JSON decided GET "${json}" decisions)
string(JSON listed LENGTH "${json}" validation per_decision)
if(NOT decisions GREATER 0 OR NOT decisions EQUAL decided OR NOT listed EQUAL decisions)
  message(FATAL_ERROR "validated ${decisions} of ${decided} decisions, ${listed} listed")
endif()
math(EXPR most "${decisions} * 3")
if(targets_compared LESS decisions OR targets_compared GREATER most OR
   NOT samples_per_target EQUAL 8)
  message(FATAL_ERROR "${targets_compared} targets for ${decisions} decisions, "
                      "${samples_per_target} samples")
endif()
# E[H] is in nats of a belief over a few thousand cells: deviations of tens of
# nats or a zero standard error would be nonsense.
if(max_abs_deviation LESS 0 OR max_abs_deviation GREATER 20 OR
   NOT max_deviation_standard_error GREATER 0 OR max_deviation_standard_error GREATER 5)
  message(FATAL_ERROR "max deviation ${max_abs_deviation} (standard error "
                      "${max_deviation_standard_error})")
endif()
# The average signed deviation is no larger in size than the largest.
string(REGEX REPLACE "^-" "" mean_size "${mean_deviation}")
if(mean_size GREATER max_abs_deviation)
  message(FATAL_ERROR "mean deviation ${mean_deviation} beyond the largest ${max_abs_deviation}")
endif()
if(chosen_agrees LESS 0 OR chosen_agrees GREATER decisions OR agreement_rate LESS 0 OR
   agreement_rate GREATER 1)
  message(FATAL_ERROR "chosen agrees ${chosen_agrees} of ${decisions} (${agreement_rate})")
endif()
# The best is among the best two; the mean size of the deviation is at least the
# mean deviation's size and at most the largest.
if(chosen_in_best_two LESS chosen_agrees OR chosen_in_best_two GREATER decisions OR
   best_two_rate LESS agreement_rate OR best_two_rate GREATER 1)
  message(FATAL_ERROR "best two ${chosen_in_best_two} (${best_two_rate}) against best "
                      "${chosen_agrees} of ${decisions}")
endif()
if(mean_abs_deviation LESS mean_size OR mean_abs_deviation GREATER max_abs_deviation)
  message(FATAL_ERROR "mean |deviation| ${mean_abs_deviation} outside [${mean_size}, "
                      "${max_abs_deviation}]")
endif()
# Each decision's chosen target comes first, with both estimates.
math(EXPR last "${decisions} - 1")
foreach(i RANGE ${last})
  string(JSON n LENGTH "${json}" validation per_decision ${i} targets)
  string(JSON mixture GET "${json}" validation per_decision ${i} targets 0 mixture)
  string(JSON sampled GET "${json}" validation per_decision ${i} targets 0 sampled)
  string(JSON se GET "${json}" validation per_decision ${i} targets 0 standard_error)
  if(n LESS 1 OR n GREATER 3 OR NOT mixture GREATER 0 OR sampled LESS 0 OR se LESS 0)
    message(FATAL_ERROR "decision ${i}: ${n} targets, mixture ${mixture}, sampled ${sampled} "
                        "+- ${se}")
  endif()
endforeach()
