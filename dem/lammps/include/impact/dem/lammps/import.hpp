// LAMMPS' output of an exported run read back as a project run file.
//
// import_lammps reads, from an export folder (export.hpp) in which `lmp`
// has run, run.json (the run's parameters and slice grid), slices.txt (fix
// ave/chunk: per slice, every sample interval, the sums of mass, m v_Z,
// kinetic energies, pair virial and wall f (x) l), globals.txt (fix
// ave/time: piston height, velocity, kinetic energy, wall forces) and
// log.lammps (version, loop time), and returns the RunRecord that
// experiments::write_run stores (run_file.hpp), so that `impact dem
// analyze` and `impact dem calibrate` read a LAMMPS run like one of the
// project's engine.
//
// Conversions, each done here only:
// - axes (axes.hpp): vectors and tensors rotated back to the project's
//   frame (y vertical);
// - stress: compute stress/atom gives per-atom *stress x volume* with
//   LAMMPS' sign, compression negative (S = -W, W_ab = sum l_a F_b over
//   half of each pair; https://docs.lammps.org/compute_stress_atom.html).
//   The project's slice stress is sigma = (1/V) sum w f (x) l, compression
//   positive (stress.hpp), V the slice's volume below the piston
//   (slices.hpp). So sigma = (-S + W_walls) / V, with W_walls the wall
//   contacts' f (x) l that the export accumulates itself (stress/atom
//   leaves fix wall/gran out). LAMMPS stores six components of the
//   per-atom virial (for a < b only l_a F_b), so the imported tensor is
//   symmetric in its pair part; diagonal components, P_yy, the pressure and
//   the principal stresses of the symmetric part are unaffected;
// - time: the sample's time plus step x dt (start_time as the engine's run);
// - the piston: its body atom's height and velocity; wall forces as the
//   engine's bottom_wall_pressure and piston_pressure.
#pragma once

#include <string>

#include "impact/dem/experiments/run_file.hpp"
#include "impact/support/provenance.hpp"

namespace impact::dem::lammps {

// From the "Loop time of T on P procs for N steps with A atoms" line of a
// LAMMPS log. ns_per_particle_step counts the grains (A - 1: the piston
// body is not a particle of the column).
struct LammpsTiming {
  double loop_seconds = 0.0;
  int procs = 0;
  long long steps = 0;
  long long atoms = 0;
  double ns_per_particle_step = 0.0;
};

struct ImportResult {
  experiments::RunRecord record;
  LammpsTiming timing;
  std::string lammps_version;  // e.g. "29 Sep 2021 - Update 2"
  std::size_t expected_samples = 0;
};

// InputError naming the file for a missing or malformed output. The record
// is complete when every sample the export asked for is there.
ImportResult import_lammps(const std::string& directory);

// Reads the timing of a LAMMPS log (InputError if it has no loop time).
LammpsTiming read_lammps_timing(const std::string& log_path);

// import_lammps, then write_run to `output` with `provenance` plus the LAMMPS
// files, version and the export's provenance as inputs.
ImportResult import_lammps_run(const std::string& directory, const std::string& output,
                               Provenance provenance);

}  // namespace impact::dem::lammps
