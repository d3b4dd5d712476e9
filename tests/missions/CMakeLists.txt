impact_add_test_suite(missions_tests
  SOURCES catalog_test.cpp lofting_test.cpp curves_io_test.cpp reproduction_test.cpp
    uncertainty_test.cpp sensitivity_test.cpp design_test.cpp body_test.cpp figures_test.cpp
    dem_calibration_test.cpp
  LIBS impact_missions GSL::gsl)
