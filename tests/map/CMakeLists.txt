amloc_add_test(map_test
  SOURCES map_loader_test.cc image_reader_test.cc wean_map_test.cc grid_map_test.cc test_files.cc
  LIBS amloc_test_support PNG::PNG ZLIB::ZLIB
)
