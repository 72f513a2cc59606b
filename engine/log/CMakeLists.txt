add_library(amloc_logs
  log_reader.cc
)
target_link_libraries(amloc_logs PUBLIC amloc_common PRIVATE ZLIB::ZLIB)
