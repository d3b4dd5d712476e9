impact_add_test_suite(dem_tests
  SOURCES
    test_contact_model.cpp
    test_walls.cpp
    test_tangential.cpp
    test_engine.cpp
    test_validation.cpp
    test_work_sharing.cpp
    test_team_barrier.cpp
  LIBS impact_dem GSL::gsl)
