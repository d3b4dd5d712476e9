# dem/lammps tests. The round trip through LAMMPS needs the `lmp` executable
# (Debian package lammps, scripts/install-deps.sh); without it only the
# tests that need no LAMMPS are built.
find_program(IMPACT_LMP_EXECUTABLE lmp)
set(sources test_axes.cpp test_contact_mapping.cpp)
if(IMPACT_LMP_EXECUTABLE)
  list(APPEND sources test_round_trip.cpp)
else()
  message(WARNING "lmp (LAMMPS) not found: the LAMMPS round-trip test is not built "
                  "(install the Debian package lammps)")
endif()
impact_add_test_suite(dem_lammps_tests SOURCES ${sources} LIBS impact_dem_lammps)
if(IMPACT_LMP_EXECUTABLE)
  target_compile_definitions(dem_lammps_tests PRIVATE IMPACT_LMP="${IMPACT_LMP_EXECUTABLE}")
endif()
