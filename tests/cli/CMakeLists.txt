# The `amloc` command line: help, error reporting (exit status, file:line: field),
# the memory refusal, and the files `localize` and `model` write. Each test runs the
# real binary through a cmake -P script that checks exit status and output.
if(NOT TARGET amloc)
  return()
endif()

set(AMLOC_CLI_MAP ${AMLOC_INTEL_MAP})
set(AMLOC_CLI_LOG ${AMLOC_INTEL_LOG})
set(AMLOC_CLI_WORK ${CMAKE_CURRENT_BINARY_DIR}/work)

# amloc_cli_test(NAME EXPECT zero|nonzero ARGS … [STDOUT regex…] [STDERR regex…]
#                [STDERR_NOT regex]): the test "cli: NAME" (amloc_command_test).
function(amloc_cli_test name)
  amloc_command_test("cli: ${name}" WORK_DIR ${AMLOC_CLI_WORK}/${name} ${ARGN})
endfunction()

amloc_cli_test(help EXPECT zero ARGS --help
  STDOUT "localize" "model")
amloc_cli_test(localize_help EXPECT zero ARGS localize --help
  STDOUT "--map" "--strict" "--memory-limit-gb")
amloc_cli_test(model_help EXPECT zero ARGS model --help
  STDOUT "--out" "--sensor")
amloc_cli_test(no_subcommand EXPECT nonzero ARGS --xy-res 0.1)

# A map YAML without `resolution`: the error names the file and the field.
amloc_cli_test(map_missing_field EXPECT nonzero
  ARGS localize --map ${AMLOC_TEST_DATA_DIR}/engine/no_resolution.yaml --log ${AMLOC_CLI_LOG} --quiet
  STDERR "amloc: error: [^\n]*no_resolution\\.yaml[^\n]*: resolution: ")
# … and a malformed value is located to its line.
amloc_cli_test(map_bad_field EXPECT nonzero
  ARGS localize --map ${AMLOC_TEST_DATA_DIR}/engine/bad_resolution.yaml --log ${AMLOC_CLI_LOG} --quiet
  STDERR "bad_resolution\\.yaml:3: resolution: must be a number")

# A malformed log line: --strict stops naming file:line and field …
amloc_cli_test(log_strict EXPECT nonzero
  ARGS localize --map ${AMLOC_CLI_MAP} --log ${AMLOC_TEST_DATA_DIR}/engine/malformed.log
       --xy-res 0.4 --angles 36 --strict --quiet
  STDERR "amloc: error: [^\n]*malformed\\.log:23: FLASER r4: ")
# A file that is no log at all (here a map image) is named as such.
amloc_cli_test(log_not_a_log EXPECT nonzero
  ARGS localize --map ${AMLOC_CLI_MAP} --log ${PROJECT_SOURCE_DIR}/maps/corridor.pgm --quiet
  STDERR "corridor\\.pgm: log: neither a CARMEN nor a CMU Wean log")
# … without it the line is skipped with a warning and the run completes.
amloc_cli_test(log_lenient EXPECT zero
  ARGS localize --map ${AMLOC_CLI_MAP} --log ${AMLOC_TEST_DATA_DIR}/engine/malformed.log
       --xy-res 0.4 --angles 36 --quiet
  STDERR "warning: skipped: [^\n]*malformed\\.log:23: FLASER r4"
  STDOUT "updates 1 "
  STDERR_NOT "error")

# Grids that do not fit are refused before anything large is allocated: with the
# memory they need and a coarser grid that would fit …
amloc_cli_test(grid_over_memory EXPECT nonzero
  ARGS localize --map ${AMLOC_CLI_MAP} --log ${AMLOC_CLI_LOG} --xy-res 0.02
       --memory-limit-gb 0.1 --representation dense --quiet
  STDERR "needs [0-9.]+ GiB, over the limit of 0\\.10 GiB" "--xy-res [0-9.]+")
# … unless the representation is auto (localize's default): then the adaptive
# belief runs, on a coarse level within the limit, and says so.
amloc_cli_test(grid_over_memory_auto EXPECT zero
  ARGS localize --map ${AMLOC_CLI_MAP} --log ${AMLOC_CLI_LOG} --xy-res 0.05 --angles 72
       --memory-limit-gb 0.2 --max-steps 10
  STDERR "the dense grid does not fit [^\n]*; adaptive"
  STDOUT "first within tolerance at update [1-3]," "coarse level 0\.1 m x 36 angles[^\n]*\(adaptive belief\)")
# The adaptive belief refuses cells finer than the map's pixels, naming both.
amloc_cli_test(adaptive_finer_than_pixels EXPECT nonzero
  ARGS localize --map ${AMLOC_CLI_MAP} --log ${AMLOC_CLI_LOG} --xy-res 0.02
       --representation adaptive --quiet
  STDERR "--xy-res: 0.02 m is finer than the map's pixels .0.05 m.")
# … and an absurd one by the grid's size (more than 2^31 cells).
amloc_cli_test(grid_absurd EXPECT nonzero
  ARGS localize --map ${AMLOC_CLI_MAP} --log ${AMLOC_CLI_LOG} --xy-res 0.0001
       --memory-limit-gb 0.1 --quiet
  STDERR "amloc: error: [^\n]*grid of [0-9]+ x [0-9]+ x 360 cells")

add_test(NAME "cli: model_sonar"
         COMMAND ${CMAKE_COMMAND} -DAMLOC=$<TARGET_FILE:amloc> -DMAP=${AMLOC_CLI_MAP}
                 -DWORK_DIR=${AMLOC_CLI_WORK}/model_sonar
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/check_model.cmake)
add_test(NAME "cli: localize_outputs"
         COMMAND ${CMAKE_COMMAND} -DAMLOC=$<TARGET_FILE:amloc> -DMAP=${AMLOC_CLI_MAP}
                 -DLOG=${AMLOC_CLI_LOG} -DWORK_DIR=${AMLOC_CLI_WORK}/localize_outputs
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/check_localize.cmake)

# `amloc entropy`: help, refusals, and the reports of its three methods.
amloc_cli_test(entropy_help EXPECT zero ARGS entropy --help
  STDOUT "--belief" "--method" "--validate")
amloc_cli_test(entropy_bad_method EXPECT nonzero
  ARGS entropy --map ${AMLOC_CLI_MAP} --belief ${AMLOC_TEST_DATA_DIR}/engine/no_resolution.yaml
       --method sampled
  STDERR "--method: sampled not in")
amloc_cli_test(entropy_no_belief EXPECT nonzero
  ARGS entropy --map ${AMLOC_CLI_MAP} --belief ${AMLOC_CLI_WORK}/entropy_no_belief/none.npy
  STDERR "--belief")
add_test(NAME "cli: entropy_outputs"
         COMMAND ${CMAKE_COMMAND} -DAMLOC=$<TARGET_FILE:amloc> -DMAP=${AMLOC_CLI_MAP}
                 -DLOG=${AMLOC_CLI_LOG} -DOTHER_MAP=${AMLOC_TEST_DATA_DIR}/maps/small.yaml
                 -DWORK_DIR=${AMLOC_CLI_WORK}/entropy_outputs
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/check_entropy.cmake)

# A run killed with SIGKILL and resumed from its checkpoint ends as an uninterrupted one.
add_test(NAME "cli: resume_after_kill"
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_resume.sh $<TARGET_FILE:amloc>
                 ${AMLOC_CLI_MAP} ${AMLOC_CLI_LOG} ${AMLOC_CLI_WORK}/resume_after_kill)

# The README's gallery figures are what its commands make.
add_test(NAME "cli: gallery"
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_gallery.sh $<TARGET_FILE:amloc>
                 ${PROJECT_SOURCE_DIR} ${AMLOC_CLI_WORK}/gallery)

# Figures as PDF and SVG wherever PNGs are drawn; merged shards draw the same bytes.
add_test(NAME "cli: figure_formats"
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_figure_formats.sh $<TARGET_FILE:amloc>
                 ${PROJECT_SOURCE_DIR}/maps ${AMLOC_CLI_MAP} ${AMLOC_CLI_LOG}
                 ${AMLOC_CLI_WORK}/figure_formats)

# An adaptive run resumed from its coarse level and from its tiles ends as an uninterrupted one.
add_test(NAME "cli: resume_adaptive"
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_resume_adaptive.sh $<TARGET_FILE:amloc>
                 ${AMLOC_CLI_MAP} ${AMLOC_CLI_LOG} ${AMLOC_CLI_WORK}/resume_adaptive)

# An adaptive run's sparse --belief-out, its entropy and pictures, against the dense run.
add_test(NAME "cli: adaptive_outputs"
         COMMAND ${CMAKE_COMMAND} -DAMLOC=$<TARGET_FILE:amloc> -DMAP=${AMLOC_CLI_MAP}
                 -DLOG=${AMLOC_CLI_LOG} -DWORK_DIR=${AMLOC_CLI_WORK}/adaptive_outputs
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/check_adaptive_outputs.cmake)

# `localize --backend vulkan` (lavapipe allowed) gives the CPU's poses and names
# the device; a device failure mid-run continues on the CPU with the same poses.
if(AMLOC_WITH_VULKAN)
  add_test(NAME "cli: localize_vulkan"
           COMMAND ${CMAKE_COMMAND} -DAMLOC=$<TARGET_FILE:amloc> -DMAP=${AMLOC_CLI_MAP}
                   -DLOG=${AMLOC_CLI_LOG} -DWORK_DIR=${AMLOC_CLI_WORK}/localize_vulkan
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/check_vulkan_localize.cmake)
  set_tests_properties("cli: localize_vulkan" PROPERTIES SKIP_REGULAR_EXPRESSION "SKIP: no Vulkan")
endif()

# `amloc navigate --validate`: the sampled reference beside the mixture at every decision.
amloc_cli_test(navigate_help EXPECT zero ARGS navigate --help
  STDOUT "--validate" "--validate-samples")
# The scan information of the mixture's E_a[H]: from the map, validated against the
# sampled reference; a name it does not know is refused by the option's name.
amloc_cli_test(navigate_scan_information_map EXPECT zero
  ARGS navigate --map ${PROJECT_SOURCE_DIR}/maps/hallway_tee.yaml --start 12,0.8,180 --seed 3
       --budget 4 --xy-res 0.2 --angles 36 --threads 2 --validate --validate-targets 2
       --validate-samples 4 --scan-information map --unscented-points
  STDOUT "validation: [1-9][0-9]* decisions")
# The navigate and experiment summaries record the decision parameters given.
add_test(NAME "cli: navigate_decision"
         COMMAND ${CMAKE_COMMAND} -DAMLOC=$<TARGET_FILE:amloc>
                 -DMAP=${PROJECT_SOURCE_DIR}/maps/hallway_tee.yaml
                 -DWORK_DIR=${AMLOC_CLI_WORK}/navigate_decision
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/check_navigate_decision.cmake)
amloc_cli_test(navigate_scan_information_bad EXPECT nonzero
  ARGS navigate --map ${PROJECT_SOURCE_DIR}/maps/office.yaml --scan-information gradient
  STDERR "--scan-information")
# The simulated robot carries the sonar ring only: navigate offers no laser options.
amloc_cli_test(navigate_sonar_only EXPECT nonzero
  ARGS navigate --map ${PROJECT_SOURCE_DIR}/maps/office.yaml --sensor laser
  STDERR "--sensor")
# `experiment active-navigation --policies`: the policies named run, in their table …
amloc_cli_test(navigation_policies EXPECT zero
  ARGS experiment active-navigation --map ${PROJECT_SOURCE_DIR}/maps/hallway_tee.yaml --runs 2
       --xy-res 0.2 --angles 36 --threads 2 --policies lookahead,wander --out out
  STDOUT "median distance m[^a-z]*lookahead +2 +[0-9][^a-z]*wander +2 +[0-9][^a-z]*paired"
         "lookahead vs wander: both localized in [0-9]")
# … and unknown and repeated names are refused.
amloc_cli_test(navigation_policies_unknown EXPECT nonzero
  ARGS experiment active-navigation --map ${PROJECT_SOURCE_DIR}/maps/hallway_tee.yaml --runs 1
       --policies active,greedy --out out
  STDERR "--policies: expected active, lookahead, wander or wall, got 'greedy'")
amloc_cli_test(navigation_policies_twice EXPECT nonzero
  ARGS experiment active-navigation --map ${PROJECT_SOURCE_DIR}/maps/hallway_tee.yaml --runs 1
       --policies lookahead,wander,lookahead --out out
  STDERR "--policies: names 'lookahead' twice")
add_test(NAME "cli: navigate_validate"
         COMMAND ${CMAKE_COMMAND} -DAMLOC=$<TARGET_FILE:amloc>
                 -DMAP=${PROJECT_SOURCE_DIR}/maps/office.yaml
                 -DWORK_DIR=${AMLOC_CLI_WORK}/navigate_validate
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/check_navigate.cmake)
# The adaptive belief drives the same navigation run as the dense one.
add_test(NAME "cli: navigate_adaptive"
         COMMAND ${CMAKE_COMMAND} -DAMLOC=$<TARGET_FILE:amloc>
                 -DMAP=${PROJECT_SOURCE_DIR}/maps/office.yaml
                 -DWORK_DIR=${AMLOC_CLI_WORK}/navigate_adaptive
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/check_navigate_adaptive.cmake)

# `--shard K/N` and `amloc merge`: merged shards are the unsharded run byte for byte
# (what each run measured apart); bad shards and shards that do not fit together are
# refused by name.
amloc_cli_test(merge_help EXPECT zero ARGS merge --help
  STDOUT "--out" "shards")
# The representations study is one run: --shard is refused, saying why.
amloc_cli_test(representations_shard_refused EXPECT nonzero
  ARGS study representations --map ${AMLOC_CLI_MAP} --log ${AMLOC_CLI_LOG} --out out --shard 0/2
  STDERR "--shard: cannot be sharded: the study is one run")
add_test(NAME "cli: shards_merged"
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_shards.sh $<TARGET_FILE:amloc>
                 ${PROJECT_SOURCE_DIR}/maps ${AMLOC_CLI_LOG} ${AMLOC_CLI_WORK}/shards_merged)
