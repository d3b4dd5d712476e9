// Two run files of the same experiment side by side: the project's engine
// against LAMMPS (the cross-check of scripts/lammps-crosscheck.sh).
//
// compare_runs summarises both (dem/experiments/summary.hpp: front speed
// v_w, stable pressure P_s for compressions; peak speed U_p and energy lost
// for pulses) and gives the relative differences (b - a) / a.
// write_profile_csv writes the per-slice P_yy (the vertical stress the
// paper plots, stress.hpp) of both runs at `profiles` sample times spread
// evenly over the run (the last one included), one row per (time, slice):
// time_s, slice_centre_m, <name a>_pyy_pa, <name b>_pyy_pa, after the
// provenance comment lines, for a plot of one over the other.
#pragma once

#include <string>

#include "impact/dem/experiments/summary.hpp"
#include "impact/support/provenance.hpp"

namespace impact::dem::lammps {

struct RunComparison {
  experiments::RunSummary a, b;
  double wave_speed_difference = 0.0;       // (b - a) / a
  double stable_pressure_difference = 0.0;  // (b - a) / a
  double peak_speed_difference = 0.0;       // (b - a) / a
  double loss_difference = 0.0;             // (b - a) / a, against the impactor
};

// InputError if the runs are not of the same kind, grid and sample times.
RunComparison compare_runs(const experiments::RunRecord& a, const std::string& file_a,
                           const experiments::RunRecord& b, const std::string& file_b);

void write_profile_csv(const std::string& path, const experiments::RunRecord& a,
                       const std::string& name_a, const experiments::RunRecord& b,
                       const std::string& name_b, std::size_t profiles,
                       const Provenance& provenance);

}  // namespace impact::dem::lammps
