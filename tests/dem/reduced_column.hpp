// The reduced column of the DEM experiment tests: the preparation of
// tests/dem/experiments/test_end_to_end.cpp (the whole pipeline) and of
// tests/dem/lammps/test_round_trip.cpp (export -> LAMMPS -> import).
//
// 400 spheres (2-3 cm) in the paper's 15 x 15 cm box make a column about
// 0.26 m high (5 populated slices of 5 cm) instead of 1.77 m. To keep the
// suites well under a minute even under AddressSanitizer, the grains are
// 1000 times softer than basalt (Y = 7.8e7 Pa: Hertz contact times grow by
// 1000^(2/5) = 16, so dt = 1e-5 s for settling and runs), the stages are
// short, the confining pressures low (1 and 5 kPa: each one settling stage
// from the column's ~6 kPa weight; lower pressures take longer to settle),
// the grains settle with their run friction, and the paper's 0.5 s wait is
// 5 ms.
#pragma once

#include <vector>

#include "impact/dem/experiments/preparation.hpp"

namespace impact::dem::testing {

// The reduced column settled at each of `pressures` [Pa], one thread.
inline experiments::PreparationSpec reduced_column(const std::vector<double>& pressures) {
  experiments::PreparationSpec spec;
  spec.column.count = 400;
  spec.column.seed = 3;
  spec.column.max_fall_time = 0.35;
  spec.column.max_stage_time = 0.2;
  spec.column.settled_energy = 3e-9;
  spec.column.settle_drag = 2.0;
  spec.settle_friction = 0.5;
  spec.pressures = pressures;
  spec.low_pressure_time_step = spec.high_pressure_time_step = 1e-5;
  spec.criterion.kinetic_energy_per_sphere = 3e-9;
  spec.criterion.max_time = 0.2;
  spec.criterion.min_time = 0.005;
  spec.criterion.check_every = 500;
  spec.criterion.piston_drag = 300.0;
  spec.relax_time = 0.005;
  spec.run.material.youngs_modulus = 7.8e7;
  spec.run.time_step = 1e-5;
  spec.run.gravity = Vec3::Zero();
  spec.run.threads = 1;
  return spec;
}

}  // namespace impact::dem::testing
