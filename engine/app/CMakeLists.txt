add_library(amloc_app
  active_driver.cc
  active_sensing_assembly.cc
  active_sensing_study.cc
  belief_files.cc
  belief_model.cc
  entropy_run.cc
  json_file.cc
  kidnap_assembly.cc
  kidnap_study.cc
  localize_checkpoint.cc
  localize_filter.cc
  localize_outputs.cc
  localize_run.cc
  localize_summary.cc
  log_input.cc
  model_export.cc
  nav_policy.cc
  navigate_figures.cc
  navigate_records.cc
  navigate_run.cc
  navigate_summary.cc
  navigation_assembly.cc
  navigation_experiment.cc
  representation_comparison.cc
  resolution_assembly.cc
  resolution_report.cc
  resolution_study.cc
  sensing_assembly.cc
  sensing_experiment.cc
  shard.cc
  shard_recorder.cc
  simulate_run.cc
  validation_tally.cc
)
target_link_libraries(amloc_app PUBLIC amloc_world amloc_adaptive amloc_eval amloc_registry amloc_filter amloc_entropy amloc_nav amloc_sim amloc_logs amloc_net amloc_io amloc_maps nlohmann_json::nlohmann_json)

# The commit the build comes from, recorded in shard manifests (read when CMake runs;
# "-dirty" marks uncommitted changes), so that `merge` refuses shards of different code.
find_package(Git QUIET)
set(AMLOC_GIT_COMMIT unknown)
if(GIT_FOUND)
  execute_process(COMMAND ${GIT_EXECUTABLE} describe --always --dirty --abbrev=40
                  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} OUTPUT_VARIABLE commit
                  OUTPUT_STRIP_TRAILING_WHITESPACE RESULT_VARIABLE failed ERROR_QUIET)
  if(NOT failed)
    set(AMLOC_GIT_COMMIT ${commit})
  endif()
endif()
set_source_files_properties(shard.cc PROPERTIES
                            COMPILE_DEFINITIONS "AMLOC_GIT_COMMIT=\"${AMLOC_GIT_COMMIT}\"")
