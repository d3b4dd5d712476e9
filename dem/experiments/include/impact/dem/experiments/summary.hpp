// One row per run: its inputs and what analysis.hpp measured, as a CSV.
//
// The study's summary (data/dem/) and the input of `impact dem calibrate`.
// Columns: id, kind, confining_pressure_pa, piston_speed_m_s,
// piston_thickness_m, piston_mass_kg, initial_height_m,
// start_bottom_pressure_pa, start_piston_pressure_pa (the pressures
// measured at the wave's start: the check of the confining pressure),
// wave_speed_m_s, wave_speed_sd_m_s, front_samples, stable_pressure_pa,
// stable_pressure_sd_pa, induced_pressure_pa, stable_horizontal_stress_pa,
// induced_horizontal_stress_pa (H_s and dH of analysis.hpp; absent from
// summaries written before them, read as NaN), peak_arrived,
// travel_distance_m,
// peak_speed_m_s, impactor_energy_per_area_j_m2,
// impactor_momentum_per_area_kg_m_s, loss_vs_grains, loss_vs_impactor,
// file. Compressions leave the pulse columns empty and vice versa. Lines
// starting with '#' carry the provenance.
#pragma once

#include <string>
#include <vector>

#include "impact/dem/experiments/analysis.hpp"
#include "impact/support/provenance.hpp"

namespace impact::dem::experiments {

struct RunSummary {
  std::string id, kind, file;
  double confining_pressure = 0.0, piston_speed = 0.0, piston_thickness = 0.0;
  double piston_mass = 0.0, initial_height = 0.0;
  double start_bottom_pressure = 0.0, start_piston_pressure = 0.0;
  // compressions
  double wave_speed = NAN, wave_speed_sd = NAN, front_samples = 0.0;
  double stable_pressure = NAN, stable_pressure_sd = NAN, induced_pressure = NAN;
  double stable_horizontal_stress = NAN, induced_horizontal_stress = NAN;
  // pulses
  bool peak_arrived = false;
  double travel_distance = NAN, peak_speed = NAN;
  double impactor_energy_per_area = NAN, impactor_momentum_per_area = NAN;
  double loss_vs_grains = NAN, loss_vs_impactor = NAN;
};

RunSummary summarise_run(const RunRecord& run, const std::string& file,
                         const FrontOptions& options = {});

void write_summary_csv(const std::string& path, const std::vector<RunSummary>& rows,
                       const Provenance& provenance);
std::vector<RunSummary> read_summary_csv(const std::string& path);

}  // namespace impact::dem::experiments
