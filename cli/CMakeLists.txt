add_executable(amloc
  main.cc
  common_options.cc
  entropy_command.cc
  experiment_command.cc
  experiment_reports.cc
  flag_names.cc
  validators.cc
  localize_command.cc
  merge_command.cc
  model_command.cc
  navigate_command.cc
  representations_study_command.cc
  shard_options.cc
  simulate_command.cc
  study_command.cc
)
target_link_libraries(amloc PRIVATE amloc_app amloc_sim CLI11::CLI11)
