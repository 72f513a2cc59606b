# Robot logs: line sources (plain and gzip files) and the CARMEN and CMU Wean parsers.
add_library(amloc_logs
  carmen_parser.cc
  field_reader.cc
  line_source.cc
  log_reader.cc
  wean_parser.cc
)
target_link_libraries(amloc_logs PUBLIC amloc_common PRIVATE ZLIB::ZLIB)
