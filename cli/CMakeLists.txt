add_executable(amloc
  main.cc
  common_options.cc
  localize_command.cc
  model_command.cc
)
target_link_libraries(amloc PRIVATE amloc_app CLI11::CLI11)
