// From run summaries to a calibration file of the estimator.
//
// What the paper fits (fits.hpp) from what it measures (analysis.hpp):
//   wave_speed (three entries): v_w = sqrt(a + b P_s^c) over every
//     compression with a front speed and a positive P_s, c free, c = 1/2 and
//     c = 1/3 (Table 1);
//   induced_pressure: P_i = k v_c^m over compressions with P_i > 0
//     (Fig. vcvsPi); and, not written to the calibration, the same law for
//     the two hydrostatic readings of P_i (analysis.hpp), the rise of
//     trace / 3, (P_i + 2 dH) / 3, and trace / 3 less P_c,
//     (P_s + 2 H_s) / 3 - P_c, each over the compressions where it is known
//     and positive (none in a summary without H_s and dH);
//   peak_speed_energy / peak_speed_momentum: U_p = k E*^alpha and
//     U_p = k M*^beta over the pulses whose peak arrived at the confining
//     pressure `peak_law_pressure` (the paper's impactor series is at 10 Pa);
//     over every arrived pulse when fewer than two are at that pressure;
//   transmission: T is the mean fraction of the impactor's energy that the
//     grains still hold when the peak reaches the bottom (1 - loss against
//     the impactor; the paper: "T is the transmission rate (0.05 in this
//     case as there is a 95% loss)"), lambda the mean distance the peak
//     travelled (the paper's 1.77 m; top slice to bottom slice here), each
//     with the standard deviation over the pulses.
// The values are written with scaling::write_calibration, every Quantity
// citing the fit and the runs it came from (`source`).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "impact/dem/experiments/fits.hpp"
#include "impact/dem/experiments/summary.hpp"
#include "impact/scaling/calibration.hpp"

namespace impact::dem::experiments {

struct CalibrationOptions {
  std::string id = "dem";
  std::string description = "Fitted by impact dem calibrate from this project's DEM runs";
  std::string source;               // where the runs are (a folder, a summary CSV)
  double peak_law_pressure = 10.0;  // [Pa]
};

struct StudyFits {
  FitResult wave_speed_free, wave_speed_half, wave_speed_third;
  FitResult induced_pressure, peak_energy, peak_momentum;
  // points == 0: not fitted
  FitResult hydrostatic_rise, hydrostatic_less_confining;
  double transmission = 0.0, transmission_sd = 0.0;
  double decay_length = 0.0, decay_length_sd = 0.0;
  std::size_t compressions = 0, pulses = 0, peak_law_pulses = 0, induced_points = 0;
};

// InputError when there are too few usable runs for a fit (it says which).
StudyFits fit_study(const std::vector<RunSummary>& rows, const CalibrationOptions& options);

scaling::Calibration to_calibration(const StudyFits& fits, const CalibrationOptions& options);

}  // namespace impact::dem::experiments
