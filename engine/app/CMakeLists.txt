add_library(amloc_app
  beam_selector.cc
  localization_metrics.cc
  localize_run.cc
  entropy_run.cc
  model_export.cc
  memory_budget.cc
  scan_assembler.cc
)
target_link_libraries(amloc_app PUBLIC amloc_filter amloc_entropy amloc_logs amloc_net amloc_io amloc_maps nlohmann_json::nlohmann_json)
