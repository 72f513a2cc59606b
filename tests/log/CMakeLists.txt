amloc_add_test(log_test
  SOURCES
    log_test_helpers.cc
    line_source_test.cc
    log_parse_test.cc
    malformed_lines_test.cc
  LIBS amloc_test_support)
