add_library(amloc_maps
  map_loader.cc
)
target_link_libraries(amloc_maps PUBLIC amloc_common PRIVATE yaml-cpp PNG::PNG ZLIB::ZLIB)
