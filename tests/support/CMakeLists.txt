impact_add_test_suite(support_tests
  SOURCES toml_reader_test.cpp hdf5_io_test.cpp csv_test.cpp
  LIBS impact_support)
