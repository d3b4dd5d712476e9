# dem: the soft-sphere discrete element engine (Hertz normal contacts with a
# dashpot, Cundall-Strack tangential springs, periodic box, bottom wall and
# piston) that produces the granular-column calibration of Sanchez, Scheeres
# & Quillen 2022. See docs/dem-engine.md.
add_library(impact_dem
  src/contact_model.cpp
  src/neighbor_list.cpp
  src/simulation.cpp
  src/checkpoint.cpp
  src/column.cpp)
target_include_directories(impact_dem PUBLIC include)
# sqrt of a negative number never happens in the force loop; without errno
# the compiler emits a bare sqrtsd (and can vectorise it). No fused
# multiply-adds: the force loop is compiled for several SIMD widths
# (simulation.cpp), and FMA contraction would make trajectories depend on
# which one the machine runs.
target_compile_options(impact_dem PRIVATE -fno-math-errno -fno-trapping-math -ffp-contract=off)
target_link_libraries(impact_dem
  PUBLIC Eigen3::Eigen OpenMP::OpenMP_CXX impact_support
  PRIVATE GSL::gsl hdf5::hdf5_cpp $<TARGET_NAME_IF_EXISTS:hdf5::hdf5> ${HDF5_LIBRARIES})

# Prints the restitution-versus-impact-speed table of docs/dem-engine.md.
add_executable(dem_restitution_table tools/restitution_table.cpp)
target_link_libraries(dem_restitution_table PRIVATE impact_dem)

# Prepares the settled benchmark bed of data/dem/ (minutes of CPU).
add_executable(dem_prepare_bed tools/prepare_bed.cpp)
target_link_libraries(dem_prepare_bed PRIVATE impact_dem)
