// What the `impact dem` commands share: the options of the commands that
// start an experiment (`impact dem run`, dem_experiments_command.cpp, and
// `impact dem export-lammps`, dem_lammps_command.cpp), the provenance of
// their outputs, and the lines they print about a run file they wrote.
#pragma once

#include <CLI/CLI.hpp>

#include "impact/dem/experiments/experiment.hpp"
#include "impact/dem/experiments/run_file.hpp"
#include "impact/support/provenance.hpp"

namespace impact::app {

// --speed (required), --piston-thickness, --duration, --time-step,
// --restitution, --sample-interval and --slice-thickness, into `spec`.
void add_experiment_options(CLI::App& command, dem::experiments::ExperimentSpec& spec);

// The command's provenance (version, commit, command line) without the
// estimator's inputs (catalog, calibration), which a DEM run does not read;
// the command adds its own inputs.
Provenance dem_provenance();

// "wrote FILE (N samples, M slices)" (", INCOMPLETE" for a run not run to
// its end), then v_w, P_s, P_i of a compression or U_p and the energy lost
// of a pulse, on standard output.
void print_run(const dem::experiments::RunRecord& record, const std::string& output);

}  // namespace impact::app
