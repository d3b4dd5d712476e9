# dem/lammps: hands the piston experiments of dem/experiments to LAMMPS
# (GRANULAR package) and reads its output back into the project's run
# files, so that `impact dem analyze` and `impact dem calibrate` work on
# LAMMPS runs unchanged. See docs/lammps.md.
add_library(impact_dem_lammps
  src/contact_mapping.cpp
  src/export.cpp
  src/import.cpp
  src/runner.cpp
  src/cluster.cpp
  src/compare.cpp)
target_include_directories(impact_dem_lammps PUBLIC include)
target_link_libraries(impact_dem_lammps
  PUBLIC impact_dem_experiments impact_dem impact_support Eigen3::Eigen
  PRIVATE nlohmann_json::nlohmann_json)
