amloc_add_test(io_test
  SOURCES npy_test.cc belief_io_test.cc sparse_belief_io_test.cc png_test.cc plot_test.cc
    directory_test.cc figure_test.cc
  LIBS amloc_test_support PNG::PNG)
