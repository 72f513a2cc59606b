# Helpers for the CLI checks (cmake -P scripts include() this): running amloc,
# and the fields its JSON outputs must hold.

# run_amloc(<arg>…): runs ${AMLOC} with the arguments, fails the test on a
# non-zero exit, and sets `stdout` and `stderr` in the caller.
function(run_amloc)
  execute_process(COMMAND "${AMLOC}" ${ARGN}
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err TIMEOUT 120)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "amloc ${ARGN} failed (${rc})\n${out}\n${err}")
  endif()
  set(stdout "${out}" PARENT_SCOPE)
  set(stderr "${err}" PARENT_SCOPE)
endfunction()

# json_require(<json> <name> <path>…): fails the test unless the JSON text holds
# every path, a path naming nested members with dots (e.g. "final.x"); `name`
# names the file in the message.
function(json_require json name)
  foreach(path ${ARGN})
    string(REPLACE "." ";" keys "${path}")
    string(JSON value ERROR_VARIABLE missing GET "${json}" ${keys})
    if(missing)
      message(FATAL_ERROR "${name} lacks ${path}: ${missing}")
    endif()
  endforeach()
endfunction()
