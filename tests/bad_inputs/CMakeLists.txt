# Bad inputs and failures, each with its promised behaviour (the index is the
# table in docs/hardening.md): the fuzz targets over their stored corpus and
# regressions, the fixed fuzz findings, logs from pipes, timestamps that go back,
# ranges that are no readings, errors mid-run, signals, and reproducibility.
find_package(Threads REQUIRED)

amloc_add_test(bad_inputs_test
  SOURCES
    fuzz_replay_test.cc
    localize_bad_inputs_test.cc
    pipe_log_test.cc
  LIBS amloc_test_support amloc_fuzz_targets Threads::Threads)

if(NOT TARGET amloc)
  return()
endif()
set(_bad ${AMLOC_TEST_DATA_DIR}/bad_inputs)
set(_map ${AMLOC_INTEL_MAP})
set(_log ${AMLOC_INTEL_LOG})
set(_work ${CMAKE_CURRENT_BINARY_DIR}/work)

# amloc_bad_cli(NAME [EXIT code] ARGS … STDERR regex…): amloc must fail cleanly (a
# non-zero exit, not a crash; with EXIT that code, cli/exit_codes.h) with stderr
# matching each regex (amloc_command_test).
function(amloc_bad_cli name)
  cmake_parse_arguments(BAD "" "EXIT" "" ${ARGN})
  set(expect nonzero)
  if(DEFINED BAD_EXIT)
    set(expect ${BAD_EXIT})
  endif()
  amloc_command_test("bad_inputs: ${name}" WORK_DIR ${_work}/${name} EXPECT ${expect}
                     ${BAD_UNPARSED_ARGUMENTS})
endfunction()

amloc_bad_cli(binary_yaml_map EXIT 3 ARGS localize --map ${_bad}/garbage.yaml --log ${_log} --quiet
  STDERR "amloc: error: [^\n]*garbage\\.yaml")
amloc_bad_cli(binary_wean_map ARGS localize --map ${_bad}/garbage.dat --log ${_log} --quiet
  STDERR "amloc: error: [^\n]*garbage\\.dat:1: header: ")
amloc_bad_cli(binary_log ARGS localize --map ${_map} --log ${_bad}/garbage.dat --xy-res 0.4
  --angles 36 --quiet
  STDERR "warning: skipped: [^\n]*garbage\\.dat:1: line: binary data" "garbage[.]dat: log: neither a CARMEN nor a CMU Wean log")
amloc_bad_cli(binary_log_strict EXIT 3 ARGS localize --map ${_map} --log ${_bad}/garbage.dat --xy-res 0.4
  --angles 36 --strict --quiet
  STDERR "amloc: error: [^\n]*garbage\\.dat:1: line: binary data")
amloc_bad_cli(xy_res_zero ARGS localize --map ${_map} --log ${_log} --xy-res 0 --quiet
  STDERR "--xy-res")
amloc_bad_cli(xy_res_negative EXIT 2 ARGS localize --map ${_map} --log ${_log} --xy-res -0.1 --quiet
  STDERR "--xy-res: must be > 0, got -0.1")
amloc_bad_cli(xy_res_nan EXIT 2 ARGS localize --map ${_map} --log ${_log} --xy-res nan --quiet
  STDERR "--xy-res: must be > 0, got nan")
amloc_bad_cli(angles_zero EXIT 2 ARGS localize --map ${_map} --log ${_log} --angles 0 --quiet
  STDERR "--angles: must be in \\[1, 36000\\], got 0")
amloc_bad_cli(png_every_negative EXIT 2 ARGS localize --map ${_map} --log ${_log} --figures-every -3 --quiet
  STDERR "--figures-every: must be > 0, got -3")
amloc_bad_cli(max_steps_negative ARGS localize --map ${_map} --log ${_log} --max-steps -2 --quiet
  STDERR "--max-steps: must be >= 0, got -2")
amloc_bad_cli(tolerance_negative ARGS localize --map ${_map} --log ${_log} --tolerance-xy -1 --quiet
  STDERR "--tolerance-xy: must be > 0, got -1")
amloc_bad_cli(other_sensor_log EXIT 3 ARGS localize --map ${_map} --log ${_log} --sensor sonar --quiet
  STDERR "--sensor: no sonar scans in the log; it has 60 laser scans: try --sensor laser")
amloc_bad_cli(summary_folder_missing EXIT 1 ARGS localize --map ${_map} --log ${_log} --summary ${CMAKE_CURRENT_BINARY_DIR}/no/such/s.json --quiet
  STDERR "s\\.json: --summary: its folder [^\n]*no/such does not exist")
amloc_bad_cli(navigate_output_folder_missing EXIT 1 ARGS navigate --map ${PROJECT_SOURCE_DIR}/maps/corridor.yaml
  --decisions ${CMAKE_CURRENT_BINARY_DIR}/no/such/d.csv
  STDERR "d\\.csv: --decisions: its folder [^\n]*no/such does not exist")
amloc_bad_cli(waypoint_off_the_map EXIT 3 ARGS simulate --map ${PROJECT_SOURCE_DIR}/maps/corridor.yaml
  --start 9,2.8,180 --controller waypoints --waypoints "6,2.8 100,100" --out ${_work}/w.log
  STDERR "--waypoints: waypoint 2 \\(100, 100\\) has no room for the robot [^\n]*; the nearest point with room is [0-9.]+, [0-9.]+")
amloc_bad_cli(empty_log ARGS localize --map ${_map} --log ${_bad}/empty.log --quiet
  STDERR "no laser scans in the log")

add_test(NAME "bad_inputs: reproducible_threads_and_runs"
         COMMAND ${CMAKE_COMMAND} -DAMLOC=$<TARGET_FILE:amloc> -DMAP=${_map} -DLOG=${_log}
                 -DWORK_DIR=${_work}/reproducible
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/check_reproducible.cmake)
foreach(sig TERM INT)
  add_test(NAME "bad_inputs: sig${sig}_mid_log"
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/signal_test.sh ${sig} $<TARGET_FILE:amloc>
                   ${_map} ${_log} ${_work}/sig${sig})
  set_tests_properties("bad_inputs: sig${sig}_mid_log" PROPERTIES TIMEOUT 120)
endforeach()
