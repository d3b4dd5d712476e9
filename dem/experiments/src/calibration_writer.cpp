#include "impact/dem/experiments/calibration_writer.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <sstream>

#include "impact/support/error.hpp"

namespace impact::dem::experiments {
namespace {

double mean_of(const std::vector<double>& v) {
  double sum = 0.0;
  for (const double x : v) sum += x;
  return sum / static_cast<double>(v.size());
}

double sd_of(const std::vector<double>& v) {
  if (v.size() < 2) return NAN;
  const double m = mean_of(v);
  double sum = 0.0;
  for (const double x : v) sum += (x - m) * (x - m);
  return std::sqrt(sum / static_cast<double>(v.size() - 1));
}

Quantity quantity(double value, double sd, const std::string& citation) {
  Quantity q;
  q.value = value;
  q.citation = citation;
  if (std::isfinite(sd) && sd > 0.0) {
    q.uncertainty.distribution = Distribution::kNormal;
    q.uncertainty.sd = sd;
  } else {
    q.note = "no uncertainty: as many points as parameters, or a parameter held fixed";
  }
  return q;
}

std::string fit_citation(const std::string& law, const FitResult& fit, const std::string& source) {
  std::ostringstream out;
  out << "impact dem calibrate: least-squares fit of " << law << " to " << fit.points << " runs of "
      << source;
  return out.str();
}

}  // namespace

StudyFits fit_study(const std::vector<RunSummary>& rows, const CalibrationOptions& options) {
  StudyFits fits;
  std::vector<double> ps, vw, vc, pi;
  // (v_c, value) of the hydrostatic readings of P_i: the rise of trace / 3,
  // and trace / 3 less P_c
  std::vector<double> rise_vc, rise, less_vc, less;
  // (x, y) kept where y is a positive number (the power laws need y > 0)
  const auto add_if_positive = [](std::vector<double>& xs, std::vector<double>& ys, double x,
                                  double y) {
    if (!(std::isfinite(y) && y > 0.0)) return;
    xs.push_back(x);
    ys.push_back(y);
  };
  std::vector<double> e_all, m_all, u_all, e_at, m_at, u_at, transmitted, distance;
  for (const RunSummary& row : rows) {
    if (row.kind == "compression") {
      if (std::isfinite(row.wave_speed) && row.wave_speed > 0.0 &&
          std::isfinite(row.stable_pressure) && row.stable_pressure > 0.0) {
        ps.push_back(row.stable_pressure);
        vw.push_back(row.wave_speed);
      }
      add_if_positive(vc, pi, row.piston_speed, row.induced_pressure);
      add_if_positive(rise_vc, rise, row.piston_speed,
                      (row.induced_pressure + 2.0 * row.induced_horizontal_stress) / 3.0);
      add_if_positive(less_vc, less, row.piston_speed,
                      (row.stable_pressure + 2.0 * row.stable_horizontal_stress) / 3.0 -
                          row.confining_pressure);
    } else if (row.kind == "pulse" && row.peak_arrived && std::isfinite(row.peak_speed)) {
      e_all.push_back(row.impactor_energy_per_area);
      m_all.push_back(row.impactor_momentum_per_area);
      u_all.push_back(row.peak_speed);
      if (std::abs(row.confining_pressure / options.peak_law_pressure - 1.0) < 1e-6) {
        e_at.push_back(row.impactor_energy_per_area);
        m_at.push_back(row.impactor_momentum_per_area);
        u_at.push_back(row.peak_speed);
      }
      transmitted.push_back(1.0 - row.loss_vs_impactor);
      distance.push_back(row.travel_distance);
    }
  }
  fits.compressions = ps.size();
  fits.induced_points = pi.size();
  fits.pulses = u_all.size();
  require(ps.size() >= 3,
          "calibration needs at least 3 compressions with a front speed and a "
          "positive stable pressure, got " +
              std::to_string(ps.size()));
  require(pi.size() >= 2,
          "calibration needs at least 2 compressions with a positive induced "
          "pressure, got " +
              std::to_string(pi.size()));
  require(u_all.size() >= 2,
          "calibration needs at least 2 pulses whose peak reached the "
          "bottom, got " +
              std::to_string(u_all.size()));
  fits.wave_speed_free = fit_wave_speed(ps, vw);
  fits.wave_speed_half = fit_wave_speed(ps, vw, 0.5);
  fits.wave_speed_third = fit_wave_speed(ps, vw, 1.0 / 3.0);
  fits.induced_pressure = fit_power_law(vc, pi);
  if (rise.size() >= 2) fits.hydrostatic_rise = fit_power_law(rise_vc, rise);
  if (less.size() >= 2) fits.hydrostatic_less_confining = fit_power_law(less_vc, less);
  const bool at_pressure = u_at.size() >= 2;
  fits.peak_law_pulses = at_pressure ? u_at.size() : u_all.size();
  // U_p is a distance over an arrival time read at the sampling interval, so
  // pulses of similar energy can give the same value; a power law through
  // equal values has exponent 0, which the estimator cannot invert.
  const std::vector<double>& u_used = at_pressure ? u_at : u_all;
  require(std::adjacent_find(u_used.begin(), u_used.end(), std::not_equal_to<>()) != u_used.end(),
          "the U_p laws need pulses with different peak speeds, but the " +
              std::to_string(u_used.size()) +
              " pulses used all give U_p = " + describe(u_used.front()) +
              " m/s (their peaks arrive at the same sample): widen the impactor range or "
              "sample more often");
  fits.peak_energy = fit_power_law(at_pressure ? e_at : e_all, at_pressure ? u_at : u_all);
  fits.peak_momentum = fit_power_law(at_pressure ? m_at : m_all, at_pressure ? u_at : u_all);
  fits.transmission = mean_of(transmitted);
  fits.transmission_sd = sd_of(transmitted);
  fits.decay_length = mean_of(distance);
  fits.decay_length_sd = sd_of(distance);
  if (!(fits.transmission > 0.0 && fits.transmission <= 1.0)) {
    throw NumericalError("the mean transmitted fraction " + describe(fits.transmission) +
                         " is outside (0, 1]");
  }
  return fits;
}

scaling::Calibration to_calibration(const StudyFits& fits, const CalibrationOptions& options) {
  scaling::Calibration c;
  c.id = options.id;
  c.description = options.description;
  c.source = options.source;
  const std::string& src = options.source;
  std::ostringstream t_cite;
  t_cite << "impact dem calibrate: mean over " << fits.pulses
         << " pulses of the fraction of the impactor's energy the grains hold when the peak "
            "reaches the bottom slice; runs of "
         << src;
  c.transmission_rate = quantity(fits.transmission, fits.transmission_sd, t_cite.str());
  c.decay_length_m = quantity(fits.decay_length, fits.decay_length_sd,
                              "impact dem calibrate: mean distance from the top slice's centre "
                              "to the bottom slice's centre travelled by the peak; runs of " +
                                  src);
  auto power = [&](const FitResult& fit, const std::string& law) {
    scaling::PowerLawQuantities q;
    q.coefficient = quantity(fit.values[0], fit.sd[0], fit_citation(law, fit, src));
    q.exponent = quantity(fit.values[1], fit.sd[1], fit_citation(law, fit, src));
    return q;
  };
  c.peak_speed_energy = power(fits.peak_energy, "U_p = k E*^alpha");
  c.peak_speed_momentum = power(fits.peak_momentum, "U_p = k M*^beta");
  c.induced_pressure = power(fits.induced_pressure, "P_i = k v_c^m");
  auto wave = [&](const FitResult& fit, const std::string& label) {
    scaling::WaveSpeedQuantities q;
    q.label = label;
    const std::string cite = fit_citation("v_w = sqrt(a + b P_s^c), " + label, fit, src);
    q.a_m2_s2 = quantity(fit.values[0], fit.sd[0], cite);
    q.b = quantity(fit.values[1], fit.sd[1], cite);
    q.c = quantity(fit.values[2], fit.sd[2], cite);
    return q;
  };
  c.wave_speed = {wave(fits.wave_speed_free, "c fitted"), wave(fits.wave_speed_half, "c = 1/2"),
                  wave(fits.wave_speed_third, "c = 1/3")};
  return c;
}

}  // namespace impact::dem::experiments
