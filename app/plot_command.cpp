// `impact plot`: figures through gnuplot (SVG and PNG).
//   plot curves       the paper's escaping-particles figure
//   plot wave-speed   v_w against pressure with the calibration's fits
//   plot uncertainty  Monte Carlo lofting-radius distributions
//   plot laws         the P_i and U_p power laws: DEM points, fit, reference
#include <iostream>
#include <memory>

#include <fmt/format.h>

#include "command_registry.hpp"
#include "commands.hpp"
#include "impact/missions/figures.hpp"
#include "impact/support/error.hpp"
#include "planning_options.hpp"

namespace impact::app {

namespace {

struct PlotOptions {
  ModelOptions model;
  CaseSelection selection;
  std::string output;
  std::string figure_format = "both";
};

struct CurvesPlotOptions : PlotOptions {
  int points = 200;
};

struct WaveSpeedPlotOptions : PlotOptions {
  std::string data;
};

struct LawsPlotOptions : PlotOptions {
  std::string data;
  std::string reference = scaling::default_calibration_path();
  double peak_law_pressure = 10.0;
};

struct UncertaintyPlotOptions : PlotOptions {
  SamplingFlags sampling;
};

void report(const std::vector<std::string>& files) {
  for (const std::string& file : files) std::cout << "wrote " << file << "\n";
}

void run_plot_curves(const CurvesPlotOptions& options) {
  if (options.points < 2) throw InputError("--points must be at least 2");
  const std::vector<missions::FigureFormat> formats =
      missions::parse_figure_formats(options.figure_format);
  missions::find_gnuplot();  // before any work: say which package is missing
  const scaling::Calibration calibration =
      scaling::load_calibration(options.model.calibration_path);
  const scaling::TransmissionLaw law = scaling::transmission_law(calibration);
  std::vector<missions::CaseCurve> curves;
  for (const missions::ImpactCase& c : selected_cases(options.model, options.selection)) {
    missions::CaseCurve curve;
    curve.evaluation = missions::evaluate_case(c, calibration, options.model.particle_radius_m);
    const auto [low, high] = missions::default_curve_range(curve.evaluation.inputs, law);
    curve.curve = missions::escape_curve(curve.evaluation.inputs, law, low, high, options.points);
    curves.push_back(std::move(curve));
  }
  report(missions::plot_escape_curves(curves, options.model.particle_radius_m, options.output,
                                      formats));
}

void run_plot_wave_speed(const WaveSpeedPlotOptions& options) {
  const std::vector<missions::FigureFormat> formats =
      missions::parse_figure_formats(options.figure_format);
  missions::find_gnuplot();
  const scaling::Calibration calibration =
      scaling::load_calibration(options.model.calibration_path);
  std::optional<missions::MeasuredPoints> measured;
  if (!options.data.empty()) measured = missions::read_wave_speed_csv(options.data);
  report(missions::plot_wave_speed(calibration, measured ? &*measured : nullptr, options.output,
                                   formats));
}

void run_plot_uncertainty(const UncertaintyPlotOptions& options) {
  const std::vector<missions::FigureFormat> formats =
      missions::parse_figure_formats(options.figure_format);
  missions::find_gnuplot();
  const scaling::Calibration calibration =
      scaling::load_calibration(options.model.calibration_path);
  const std::vector<missions::UncertaintyResult> results =
      propagate_selected(options.model, options.selection, options.sampling, calibration);
  report(missions::plot_uncertainty(results, options.output, formats));
}

// Three figures from a DEM summary: P_i against v_c (compressions), U_p
// against E* and against M* (the pulses at the peak-law pressure), each with
// the law of --calibration (fitted to these runs) and of --reference.
void run_plot_laws(const LawsPlotOptions& options) {
  if (!(options.peak_law_pressure > 0.0)) {
    throw InputError("--peak-law-pressure must be positive, got " +
                     describe(options.peak_law_pressure));
  }
  const std::vector<missions::FigureFormat> formats =
      missions::parse_figure_formats(options.figure_format);
  missions::find_gnuplot();
  const scaling::Calibration fitted = scaling::load_calibration(options.model.calibration_path);
  const scaling::Calibration reference = scaling::load_calibration(options.reference);
  const auto figure = [&](const std::string& title, const char* law, const char* x_label,
                          const char* y_label,
                          scaling::PowerLaw (*law_of)(const scaling::Calibration&),
                          missions::MeasuredPoints points) {
    missions::PowerLawFigure f;
    f.title = title;
    f.law_text = law;
    f.x_label = x_label;
    f.y_label = y_label;
    f.fitted = law_of(fitted);
    f.reference = law_of(reference);
    f.fitted_label = fitted.id;
    f.reference_label = reference.id;
    f.measured = std::move(points);
    return f;
  };
  // The pulses of the U_p laws, by the rule of fit_study (dem/experiments
  // calibration_writer.hpp), which this mirrors (the app is built without
  // dem/ too): those at --peak-law-pressure or, when fewer than two are,
  // every pulse; `which` says which it was.
  const auto peak_points = [&](const char* x_column, std::string& which) {
    missions::MeasuredPoints at =
        missions::read_csv_points(options.data, x_column, "peak_speed_m_s", "confining_pressure_pa",
                                  options.peak_law_pressure);
    if (at.x.size() >= 2) {
      which = fmt::format("pulses at P_c = {:g} Pa", options.peak_law_pressure);
      return at;
    }
    which = fmt::format("every pulse: fewer than two at P_c = {:g} Pa", options.peak_law_pressure);
    return missions::read_csv_points(options.data, x_column, "peak_speed_m_s");
  };
  std::string energy_pulses, momentum_pulses;
  missions::MeasuredPoints energy_points =
      peak_points("impactor_energy_per_area_j_m2", energy_pulses);
  missions::MeasuredPoints momentum_points =
      peak_points("impactor_momentum_per_area_kg_m_s", momentum_pulses);
  std::vector<std::string> files;
  const auto draw = [&](const missions::PowerLawFigure& f, const char* suffix) {
    for (const std::string& file : missions::plot_power_law(f, options.output + suffix, formats))
      files.push_back(file);
  };
  draw(figure("Pressure induced by a compressing piston", "P_i = k v_c^m", "piston speed v_c (m/s)",
              "induced pressure P_i (Pa)", &scaling::induced_pressure_law,
              missions::read_csv_points(options.data, "piston_speed_m_s", "induced_pressure_pa")),
       "_induced_pressure");
  draw(figure("Speed of the energy peak, " + energy_pulses, "U_p = k E*^alpha",
              "impactor energy per area E* (J/m^2)", "peak speed U_p (m/s)",
              &scaling::peak_speed_energy_law, std::move(energy_points)),
       "_peak_energy");
  draw(figure("Speed of the energy peak, " + momentum_pulses, "U_p = k M*^beta",
              "impactor momentum per area M* (kg/(m s))", "peak speed U_p (m/s)",
              &scaling::peak_speed_momentum_law, std::move(momentum_points)),
       "_peak_momentum");
  report(files);
}

CLI::App* add_plot_subcommand(CLI::App& plot, const char* name, const char* description,
                              PlotOptions& options, const char* default_output) {
  CLI::App* command = plot.add_subcommand(name, description);
  add_model_options(*command, options.model);
  command->remove_option(command->get_option("--format"));
  options.output = default_output;
  command->add_option("--output", options.output, "Output path without extension")
      ->capture_default_str();
  command->add_option("--figure-format", options.figure_format, "svg, png or both")
      ->capture_default_str();
  return command;
}

}  // namespace

void setup_plot(CLI::App& app) {
  CLI::App* plot = app.add_subcommand(
      "plot", "Figures as SVG and PNG, drawn by gnuplot (Debian package gnuplot-nox).");
  plot->require_subcommand(1);

  auto curves = std::make_shared<CurvesPlotOptions>();
  CLI::App* c = add_plot_subcommand(
      *plot, "curves",
      "The paper's escaping-particles figure: the largest grain radius r_p (m) reaching escape "
      "speed against the distance R (m) from the contact's edge, log-log, one line per case, "
      "with the r_p = R limit and the r_p = --particle-radius-m line.",
      *curves, "figures/escape_curves");
  add_case_selection(*c, curves->selection);
  c->add_option("--points", curves->points, "Distances per curve")->capture_default_str();
  c->callback([curves]() { run_plot_curves(*curves); });

  auto wave = std::make_shared<WaveSpeedPlotOptions>();
  CLI::App* w = add_plot_subcommand(
      *plot, "wave-speed",
      "Compression-front speed v_w (m/s) against stable pressure P (Pa), log-log: the "
      "calibration's fits v_w = sqrt(a + b P^c), and measured points from --data.",
      *wave, "figures/wave_speed");
  w->add_option(
      "--data", wave->data,
      "CSV of measured points: a DEM summary (columns stable_pressure_pa, wave_speed_m_s) "
      "or any CSV with pressure_pa and wave_speed_m_s");
  w->callback([wave]() { run_plot_wave_speed(*wave); });

  auto laws = std::make_shared<LawsPlotOptions>();
  CLI::App* l = add_plot_subcommand(
      *plot, "laws",
      "The power laws fitted to DEM runs: P_i (Pa) against v_c (m/s) over the compressions, U_p "
      "(m/s) against E* (J/m^2) and M* (kg/(m s)) over the pulses at --peak-law-pressure (every "
      "pulse when fewer than two are there, as the fit takes them), each with the law of "
      "--calibration and of --reference; three figures <output>_*. Runs with a value <= 0 "
      "are not drawn (log axes) and are counted in the legend.",
      *laws, "figures/dem_laws");
  l->add_option("--data", laws->data, "DEM summary CSV (impact dem analyze / sweep)")->required();
  l->add_option("--reference", laws->reference, "Calibration to compare with")
      ->capture_default_str();
  l->add_option("--peak-law-pressure", laws->peak_law_pressure,
                "Confining pressure [Pa] of the pulses the U_p laws are fitted to")
      ->capture_default_str();
  l->callback([laws]() { run_plot_laws(*laws); });

  auto uncertainty = std::make_shared<UncertaintyPlotOptions>();
  CLI::App* u = add_plot_subcommand(
      *plot, "uncertainty",
      "Monte Carlo lofting-radius distributions (m): the cumulative fraction of samples against "
      "R, one line per case (see `impact uncertainty`).",
      *uncertainty, "figures/lofting_uncertainty");
  add_case_selection(*u, uncertainty->selection);
  add_sampling_options(*u, uncertainty->sampling, 2000);
  u->callback([uncertainty]() { run_plot_uncertainty(*uncertainty); });
}

const CommandRegistration kRegistration{"plot", 60, &setup_plot};

}  // namespace impact::app
