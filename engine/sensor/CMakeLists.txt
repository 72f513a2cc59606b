add_library(amloc_sensor
  beam_model.cc
  range_table.cc
  ray_cast.cc
  sensor_rig.cc
)
target_link_libraries(amloc_sensor PUBLIC amloc_common amloc_maps amloc_logs TBB::tbb)
