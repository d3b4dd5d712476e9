// Command-line options shared by the `impact dem` commands that start an
// experiment: `impact dem run` (dem_experiments_command.cpp) and `impact dem
// export-lammps` (dem_lammps_command.cpp).
#pragma once

#include <CLI/CLI.hpp>

#include "impact/dem/experiments/experiment.hpp"

namespace impact::app {

// --speed (required), --piston-thickness, --duration, --time-step,
// --restitution, --sample-interval and --slice-thickness, into `spec`.
void add_experiment_options(CLI::App& command, dem::experiments::ExperimentSpec& spec);

}  // namespace impact::app
