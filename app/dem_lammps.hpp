// `impact dem export-lammps`, `impact dem import-lammps` and the LAMMPS
// options of `impact dem sweep` (--engine lammps, --slurm DIR), defined in
// dem_lammps_command.cpp; the logic is in dem/lammps/.
#pragma once

#include <CLI/CLI.hpp>
#include <string>

#include "impact/dem/experiments/sweep.hpp"
#include "impact/support/provenance.hpp"

namespace impact::app {

void setup_dem_lammps(CLI::App& dem);

struct LammpsSweepCommandOptions {
  std::string engine = "project";  // or "lammps"
  std::string slurm;               // folder: write Slurm jobs instead of running
  std::string lmp = "lmp";
  int mpi_ranks = 1;
  std::string time_limit = "04:00:00";
  std::string partition;
};

void add_lammps_sweep_options(CLI::App& sweep, LammpsSweepCommandOptions& options);

// Runs the sweep on LAMMPS or writes its Slurm jobs when the options ask for
// it; returns false (doing nothing) for the project's engine.
bool run_sweep_elsewhere(const std::string& file, const dem::experiments::SweepOptions& sweep,
                         const LammpsSweepCommandOptions& options, const Provenance& provenance);

}  // namespace impact::app
