// What the `impact dem` commands share: the options of the commands that
// start an experiment (`impact dem run`, dem_experiments_command.cpp, and
// `impact dem export-lammps`, dem_lammps_command.cpp) and the provenance of
// their outputs.
#pragma once

#include <CLI/CLI.hpp>

#include "impact/dem/experiments/experiment.hpp"
#include "impact/support/provenance.hpp"

namespace impact::app {

// --speed (required), --piston-thickness, --duration, --time-step,
// --restitution, --sample-interval and --slice-thickness, into `spec`.
void add_experiment_options(CLI::App& command, dem::experiments::ExperimentSpec& spec);

// The command's provenance (version, commit, command line) without the
// estimator's inputs (catalog, calibration), which a DEM run does not read;
// the command adds its own inputs.
Provenance dem_provenance();

}  // namespace impact::app
