// Running LAMMPS on an export folder, and a whole experiment through it.
//
// run_lmp starts `lmp -in in.lmp -log log.lammps -screen none -nocite` in
// the export folder (https://docs.lammps.org/Run_options.html), or, with
// mpi_ranks > 1, `mpirun -np N lmp ...` (Open MPI's mpirun; as root it needs
// --allow-run-as-root, which is added then), waits for it and fails with the
// log's ERROR line if it fails. LAMMPS is an external process: the project
// neither links it nor depends on its build.
//
// run_experiment_on_lammps is the project's run_experiment
// (dem/experiments/experiment.hpp) done by LAMMPS: export (export.hpp),
// run_lmp, import (import.hpp) into the same run file format. It is not
// resumable the way the engine's runs are (LAMMPS restarts would need their
// own files): an interrupted run is rerun from the start.
#pragma once

#include <string>

#include "impact/dem/lammps/export.hpp"
#include "impact/dem/lammps/import.hpp"

namespace impact::dem::lammps {

struct RunnerOptions {
  std::string lmp = "lmp";        // executable (a name is looked up in PATH)
  std::string mpirun = "mpirun";  // used when mpi_ranks > 1
  int mpi_ranks = 1;
};

// Runs LAMMPS in `directory`; returns the timing of its log. InputError if
// the executable cannot be started, NumericalError if LAMMPS fails.
LammpsTiming run_lmp(const std::string& directory, const RunnerOptions& options);

struct LammpsRun {
  ExportResult exported;
  ImportResult imported;
};

// Export into `work_dir`, run LAMMPS there, import into `output` (a run file).
LammpsRun run_experiment_on_lammps(const std::string& sample, const ExportSpec& spec,
                                   const std::string& work_dir, const std::string& output,
                                   const RunnerOptions& options, const Provenance& provenance);

}  // namespace impact::dem::lammps
