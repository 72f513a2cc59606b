add_library(amloc_app
  beam_selector.cc
  entropy_run.cc
  localization_metrics.cc
  localize_run.cc
  memory_budget.cc
  model_export.cc
  navigate_run.cc
  navigation_experiment.cc
  resolution_study.cc
  scan_assembler.cc
  sensing_experiment.cc
  simulate_run.cc
)
target_link_libraries(amloc_app PUBLIC amloc_filter amloc_entropy amloc_nav amloc_sim amloc_logs amloc_net amloc_io amloc_maps nlohmann_json::nlohmann_json)
