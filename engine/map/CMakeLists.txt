add_library(amloc_maps
  grid_map.cc
  image_reader.cc
  map_loader.cc
  png_reader.cc
  ros_map.cc
  wean_map.cc
)
target_link_libraries(amloc_maps PUBLIC amloc_common PRIVATE yaml-cpp PNG::PNG ZLIB::ZLIB)
