# The `impact` executable. Every app/*_command.cpp is one subcommand that
# registers itself (command_registry.hpp); dem_*_command.cpp files need the
# DEM experiments library and are built only when it is (with dem_options.cpp,
# the experiment options they share).
file(GLOB command_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_command.cpp)
if(NOT TARGET impact_dem_experiments)
  list(FILTER command_sources EXCLUDE REGEX "/dem_[^/]*_command\\.cpp$")
endif()
add_executable(impact main.cpp command_registry.cpp model_options.cpp ${command_sources})
target_link_libraries(impact PRIVATE impact_missions impact_scaling impact_support CLI11::CLI11
                                     fmt::fmt)
if(TARGET impact_dem_experiments)
  target_sources(impact PRIVATE dem_options.cpp)
  target_link_libraries(impact PRIVATE impact_dem_experiments)
endif()
if(TARGET impact_dem_lammps)
  target_link_libraries(impact PRIVATE impact_dem_lammps)
endif()
set_target_properties(impact PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
