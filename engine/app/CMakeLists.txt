add_library(amloc_app
  entropy_run.cc
  active_sensing_study.cc
  localize_outputs.cc
  localize_run.cc
  localize_summary.cc
  model_export.cc
  navigate_run.cc
  navigation_experiment.cc
  resolution_report.cc
  resolution_study.cc
  sensing_experiment.cc
)
target_link_libraries(amloc_app PUBLIC amloc_world amloc_eval amloc_registry amloc_filter amloc_entropy amloc_nav amloc_sim amloc_logs amloc_net amloc_io amloc_maps nlohmann_json::nlohmann_json)
