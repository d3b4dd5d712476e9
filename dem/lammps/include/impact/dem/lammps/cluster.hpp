// A sweep (dem/experiments/sweep.hpp) done by LAMMPS, here or on a cluster.
//
// run_sweep_on_lammps is run_sweep with LAMMPS as the engine: it prepares the
// samples if any is missing (with the project's engine: the preparation is
// one settling chain), then takes every run whose run file is not complete
// through export -> lmp -> import (runner.hpp), in
// <runs_dir>/lammps/<run id>/, writing the same run file the engine would,
// and finally the sweep's summary and calibration. Runs are redone from the
// start if interrupted (no LAMMPS restart files).
//
// write_slurm_sweep writes instead, for a cluster with Slurm
// (https://slurm.schedmd.com/job_array.html), into one folder:
//   <run id>/in.lmp, data.lmp, run.json   one export per run not yet complete;
//   runs.txt                              the run folders, one per line;
//   job.sbatch                            a job array, task i runs line i+1 of
//                                         runs.txt with `srun lmp` in its folder;
//   import.sh                             after the jobs: `impact dem
//                                         import-lammps` of every folder into
//                                         the sweep's run files, then `impact
//                                         dem sweep FILE --engine lammps`'s
//                                         summary/calibration via `impact dem
//                                         analyze` and `impact dem calibrate`.
// The samples must exist (impact dem prepare), since they are the exports'
// input.
#pragma once

#include <cstddef>
#include <iosfwd>
#include <string>

#include "impact/dem/experiments/sweep.hpp"
#include "impact/dem/lammps/runner.hpp"

namespace impact::dem::lammps {

struct LammpsSweepOptions {
  RunnerOptions runner;
  std::size_t radius_types = 8;
};

// Returns the number of runs done.
std::size_t run_sweep_on_lammps(const experiments::Sweep& sweep,
                                const experiments::SweepOptions& options,
                                const LammpsSweepOptions& lammps, const Provenance& provenance,
                                std::ostream& log);

struct SlurmOptions {
  int ranks_per_run = 1;  // MPI ranks (Slurm tasks) per run
  std::string time_limit = "04:00:00";
  std::string partition;          // empty: the cluster's default
  std::string impact = "impact";  // how import.sh calls this tool
  std::size_t radius_types = 8;
};

// Returns the number of jobs written (runs not yet complete).
std::size_t write_slurm_sweep(const experiments::Sweep& sweep, const std::string& directory,
                              const SlurmOptions& options, const Provenance& provenance,
                              std::ostream& log);

}  // namespace impact::dem::lammps
