#include "dem_options.hpp"

#include <iostream>

#include "commands.hpp"
#include "impact/dem/experiments/summary.hpp"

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

void print_run(const dem::experiments::RunRecord& record, const std::string& output) {
  const dem::experiments::RunSummary row = dem::experiments::summarise_run(record, output);
  std::cout << "wrote " << output << " (" << record.samples.size() << " samples, "
            << record.grid.count << " slices" << (record.complete ? "" : ", INCOMPLETE") << ")\n";
  if (row.kind == "compression") {
    std::cout << "v_w = " << row.wave_speed << " +- " << row.wave_speed_sd
              << " m/s, P_s = " << row.stable_pressure << " Pa, P_i = " << row.induced_pressure
              << " Pa\n";
  } else {
    std::cout << "U_p = " << row.peak_speed << " m/s (arrived: " << row.peak_arrived
              << "), energy lost " << row.loss_vs_grains << " of the grains' maximum, "
              << row.loss_vs_impactor << " of the impactor's\n";
  }
}

}  // namespace impact::app
