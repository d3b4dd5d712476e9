#include "dem_options.hpp"

#include "commands.hpp"

namespace impact::app {

void add_experiment_options(CLI::App& command, dem::experiments::ExperimentSpec& spec) {
  command.add_option("--speed", spec.piston_speed, "Downward piston speed [m/s]")->required();
  command.add_option("--piston-thickness", spec.piston_thickness,
                     "Piston thickness [m] (0: the sample's, 4 cm)");
  command.add_option("--duration", spec.duration, "Data collected [s]")->capture_default_str();
  command.add_option("--time-step", spec.time_step, "dt [s]")->capture_default_str();
  command.add_option("--restitution", spec.restitution, "e during the run")->capture_default_str();
  command.add_option("--sample-interval", spec.sample_interval, "[s]")->capture_default_str();
  command.add_option("--slice-thickness", spec.slice_thickness, "[m]")->capture_default_str();
}

Provenance dem_provenance() {
  Provenance provenance = command_provenance(ModelOptions{});
  provenance.inputs.clear();
  return provenance;
}

}  // namespace impact::app
