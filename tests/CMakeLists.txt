# The test tree mirrors the modules: tests/support, tests/scaling,
# tests/missions, tests/dem, tests/app. Each folder builds one GoogleTest
# executable registered with CTest.
# The tests/ folder: shared test headers (test_text.hpp) live here.
set(IMPACT_TEST_DATA_DIR "${CMAKE_CURRENT_SOURCE_DIR}")

function(impact_add_test_suite name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest_main GTest::gmock)
  target_include_directories(${name} PRIVATE ${IMPACT_TEST_DATA_DIR})
  target_compile_definitions(${name} PRIVATE
    IMPACT_DATA_DIR="${IMPACT_DATA_DIR}"
    IMPACT_TEST_DATA_DIR="${IMPACT_TEST_DATA_DIR}"
    IMPACT_BINARY_DIR="${CMAKE_BINARY_DIR}")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 NO_PRETTY_VALUES)
endfunction()

foreach(module support scaling missions app)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/CMakeLists.txt)
    add_subdirectory(${module})
  endif()
endforeach()
if(TARGET impact_dem AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/dem/CMakeLists.txt)
  add_subdirectory(dem)
endif()
if(TARGET impact_dem_experiments AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/dem/experiments/CMakeLists.txt)
  add_subdirectory(dem/experiments)
endif()
if(TARGET impact_dem_lammps AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/dem/lammps/CMakeLists.txt)
  add_subdirectory(dem/lammps)
endif()
