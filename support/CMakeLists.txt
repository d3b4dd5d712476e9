# support: what every module shares and nothing physical: user-facing
# errors, checked reading of TOML input files, CSV lines, HDF5 helpers and
# provenance.
set(build_info_dir ${CMAKE_CURRENT_BINARY_DIR}/generated)
add_custom_target(impact_build_info
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${CMAKE_SOURCE_DIR} -DVERSION=${PROJECT_VERSION}
          -DOUTPUT=${build_info_dir}/impact_build_info.hpp -P ${CMAKE_SOURCE_DIR}/cmake/build_info.cmake
  BYPRODUCTS ${build_info_dir}/impact_build_info.hpp
  COMMENT "Recording the git commit for provenance")

add_library(impact_support
  src/csv.cpp
  src/toml_reader.cpp
  src/hdf5_io.cpp
  src/provenance.cpp)
add_dependencies(impact_support impact_build_info)
target_include_directories(impact_support PUBLIC include PRIVATE ${build_info_dir})
target_link_libraries(impact_support PUBLIC tomlplusplus::tomlplusplus hdf5::hdf5_cpp hdf5::hdf5)
