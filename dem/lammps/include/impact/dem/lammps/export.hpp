// A project experiment as a LAMMPS run: data file, input script and the
// metadata the importer needs.
//
// From a settled sample (the engine's HDF5 checkpoint, dem/checkpoint.hpp)
// and an experiment (dem/experiments/experiment.hpp: a constant-velocity
// compression or a pulse), export_lammps writes into one folder:
//
//   data.lmp  `read_data` file (https://docs.lammps.org/read_data.html),
//             atom_style sphere: every sphere with its diameter and density
//             (so that LAMMPS' mass is the project's), position, velocity
//             and spin in LAMMPS' frame (axes.hpp), atom type = radius class
//             (contact_mapping.hpp); one more atom, the piston (below);
//   in.lmp    the input script: units si; boundary p p f (periodic
//             horizontally, as the project's box); pair_style granular with
//             the mapped constants (each one's mapping in the comments);
//             fix wall/gran zplane 0 for the bottom wall; the piston; fix
//             nve/sphere (velocity Verlet, as the engine); the time step;
//             the per-slice diagnostics; `run`;
//   run.json  the run's RunParameters, slice grid, step counts and the
//             export's provenance, read back by import.hpp.
//
// The piston. Its contact plane is `fix wall/gran/region` on a `region
// plane` (normal -Z) that moves with an equal-style variable
// (https://docs.lammps.org/region.html, keyword move): the plane sits at the
// height of one extra atom, the piston body, of the piston's mass, that no
// pair or wall interacts with (neigh_modify exclude). For a compression the
// body has the downward speed v_c and zero force (fix setforce 0 0 0), so
// the plane moves at exactly v_c, the engine's prescribed-velocity piston.
// For a pulse it starts with the downward kick speed and feels, through
// fix setforce with a variable, the confining force plus minus the sum of
// the wall forces on the grains (the `contacts` per-atom arrays of the wall
// fixes, summed by compute reduce): the engine's free piston with one
// vertical degree of freedom, m y'' = F_applied + F_contacts. This is
// closer to the project's flat slab than a rigid body of spheres (fix rigid
// with constrained motion), whose bumpy face would change the contact law
// at the top.
//
// The diagnostics (https://docs.lammps.org/compute_chunk_atom.html,
// https://docs.lammps.org/compute_stress_atom.html,
// https://docs.lammps.org/fix_ave_chunk.html): every sample interval,
// per 5 cm slice (compute chunk/atom bin/1d z, a sphere in the slice of its
// centre as in slices.hpp), fix ave/chunk writes the sums of mass, m v_Z
// (for the mass-weighted mean vertical velocity), translational (ke/atom)
// and rotational (erotate/sphere/atom) kinetic energy, the per-atom virial
// of the pair forces (compute stress/atom NULL virial: half of each pair to
// each sphere, which is the project's weight 1/2 for a contact across two
// slices and 1 within one) and the wall contacts' f (x) l (which
// stress/atom leaves out) to slices.txt; fix ave/time writes the piston's
// height, velocity and kinetic energy and the wall forces to globals.txt.
//
// Tiling (`tile_x`, `tile_z` > 1) repeats the periodic sample horizontally:
// a settled periodic packing tiled is still settled, and its box, piston
// mass and confining force scale with the area, so the pressure and the
// physics per unit area are the same; it is how a column ten times the
// paper's is made without settling one.
#pragma once

#include <cstdint>
#include <string>

#include "impact/dem/experiments/experiment.hpp"
#include "impact/dem/experiments/run_file.hpp"
#include "impact/dem/lammps/contact_mapping.hpp"
#include "impact/support/provenance.hpp"

namespace impact::dem::lammps {

// File names inside an export folder.
struct ExportFiles {
  static constexpr const char* kData = "data.lmp";
  static constexpr const char* kInput = "in.lmp";
  static constexpr const char* kMetadata = "run.json";
  static constexpr const char* kSlices = "slices.txt";
  static constexpr const char* kGlobals = "globals.txt";
  static constexpr const char* kLog = "log.lammps";
};

struct ExportSpec {
  experiments::ExperimentSpec experiment;  // kind, speed, duration, dt, ... (threads unused)
  int tile_x = 1, tile_z = 1;              // copies of the sample along x and z
  std::size_t radius_types = 8;            // radius classes (contact_mapping.hpp)
  std::size_t wall_classes = 0;            // wall fixes per wall (0: one per radius class)
  // When not empty: also write the state the LAMMPS run starts from (tiled,
  // tangential springs unloaded) as a project checkpoint, so that the
  // engine can run the identical experiment (`impact dem run --sample`).
  std::string engine_sample;
};

struct ExportResult {
  std::string directory;
  experiments::RunParameters parameters;
  experiments::SliceGrid grid;
  std::size_t spheres = 0;
  std::int64_t steps = 0, steps_per_sample = 0;
  LammpsContactLaw law;
  RadiusTypes types;
};

// Writes data.lmp, in.lmp and run.json into `directory` (created if
// missing). InputError for a bad sample or experiment.
ExportResult export_lammps(const std::string& sample, const ExportSpec& spec,
                           const std::string& directory, const Provenance& provenance);

// "NX,NZ" -> tile counts; InputError unless two positive integers.
void parse_tile(const std::string& text, int& tile_x, int& tile_z);

}  // namespace impact::dem::lammps
