# Robot logs: line sources (plain and gzip files), the CARMEN and CMU Wean parsers,
# scans assembled from records, and the log surgery of the studies.
add_library(amloc_logs
  carmen_parser.cc
  field_reader.cc
  line_source.cc
  log_reader.cc
  log_surgery.cc
  scan_assembler.cc
  scan_reader.cc
  sensor_kind.cc
  wean_parser.cc
)
target_link_libraries(amloc_logs PUBLIC amloc_common PRIVATE amloc_io ZLIB::ZLIB)
