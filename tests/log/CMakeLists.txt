amloc_add_test(log_test SOURCES log_reader_test.cc LIBS amloc_test_support)
