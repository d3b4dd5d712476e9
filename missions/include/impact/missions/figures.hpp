// Figures, drawn by gnuplot (Debian package gnuplot-nox).
//
// Each function writes a gnuplot script with the data inline (datablocks),
// runs `gnuplot` on it once per format (terminals `svg` and `pngcairo`) and
// returns the files written. The program is `gnuplot` on PATH, or
// $IMPACT_GNUPLOT; when it is missing an InputError says which package to
// install. Figures:
//   - escape curves (the paper's escaping-particles figure): largest escaping
//     grain radius r_p (m) against distance R (m) from the contact's edge,
//     log-log, one line per case, the r_p = R limit and the r_p = 5 mm line;
//   - wave speed: v_w (m/s) against stable pressure P (Pa), the
//     calibration's fits v_w = sqrt(a + b P^c), and measured points from a
//     CSV (a DEM summary) when given;
//   - lofting-radius distributions: the empirical cumulative distribution of
//     each case's Monte Carlo lofting radii (log R axis; a curve starts at
//     the fraction of samples with no lofting);
//   - a power law y = k x^m (the paper's P_i law and U_p laws), log-log:
//     measured points from a CSV (a DEM summary), the law fitted to them (a
//     calibration) and the same law from a reference calibration (the
//     paper's).
#pragma once

#include <string>
#include <vector>

#include "impact/missions/curves_io.hpp"
#include "impact/missions/uncertainty.hpp"
#include "impact/scaling/calibration.hpp"
#include "impact/scaling/power_law.hpp"

namespace impact::missions {

enum class FigureFormat { kSvg, kPng };
// "svg" | "png" | "both".
std::vector<FigureFormat> parse_figure_formats(const std::string& name);

// The gnuplot program to run; InputError naming gnuplot-nox when it is not found.
std::string find_gnuplot();

// Each writes <output_base>.svg and/or <output_base>.png and returns the paths.
std::vector<std::string> plot_escape_curves(const std::vector<CaseCurve>& curves,
                                            double grain_radius_m, const std::string& output_base,
                                            const std::vector<FigureFormat>& formats);

// Measured (x, y) points read from a CSV (read_wave_speed_csv,
// read_csv_points). Only positive pairs are kept: a row whose x or y is zero
// or negative cannot be drawn on log axes and is left out, counted in
// left_out (the v_w and P_i fits of the DEM study leave such compressions
// out too: dem/experiments calibration_writer.hpp). A cell that is not a
// number is an InputError.
struct MeasuredPoints {
  std::vector<double> x, y;
  std::size_t left_out = 0;
};

// Pressure [Pa] as x and wave speed [m/s] as y, from a CSV whose header names
// stable_pressure_pa (a DEM summary of dem/experiments) or pressure_pa, and
// wave_speed_m_s; '#' lines and rows missing either value (pulse runs) are
// skipped. InputError if no point is left.
MeasuredPoints read_wave_speed_csv(const std::string& path);

std::vector<std::string> plot_wave_speed(const scaling::Calibration& calibration,
                                         const MeasuredPoints* measured,
                                         const std::string& output_base,
                                         const std::vector<FigureFormat>& formats);

// The points of a CSV's columns named x_column and y_column (header row;
// '#' lines skipped; rows with either cell empty skipped, as a DEM summary
// leaves a compression's U_p empty). With filter_column, only the rows whose
// value there equals filter_value (relative 1e-6) are kept, and there may be
// none; without it, InputError if no point is left.
MeasuredPoints read_csv_points(const std::string& path, const std::string& x_column,
                               const std::string& y_column, const std::string& filter_column = "",
                               double filter_value = 0.0);

struct PowerLawFigure {
  std::string title, x_label, y_label;
  std::string law_text;  // e.g. "P_i = k v_c^m"
  scaling::PowerLaw fitted, reference;
  std::string fitted_label, reference_label;
  MeasuredPoints measured;
};
std::vector<std::string> plot_power_law(const PowerLawFigure& figure,
                                        const std::string& output_base,
                                        const std::vector<FigureFormat>& formats);

std::vector<std::string> plot_uncertainty(const std::vector<UncertaintyResult>& results,
                                          const std::string& output_base,
                                          const std::vector<FigureFormat>& formats);

}  // namespace impact::missions
