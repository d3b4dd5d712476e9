#include "impact/dem/experiments/analysis.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "impact/dem/experiments/fits.hpp"
#include "impact/support/error.hpp"

namespace impact::dem::experiments {
namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
}  // namespace

std::size_t top_slice(const RunRecord& run) {
  require(run.grid.count > 0, "run " + run.parameters.id + " has no slices");
  if (!run.samples.empty()) {
    const std::vector<double>& count = run.samples.front().sphere_count;
    for (std::size_t k = count.size(); k-- > 0;) {
      if (count[k] > 0.0) return k;
    }
  }
  return std::min(run.grid.index(run.parameters.initial_height * (1.0 - 1e-12)),
                  run.grid.count - 1);
}

std::optional<double> front_height(const std::vector<double>& vy, const SliceGrid& grid,
                                   std::size_t top, double piston_speed, double velocity_fraction) {
  const double threshold = velocity_fraction * piston_speed;
  // Downward speed of slice k.
  auto down = [&](std::size_t k) { return -vy[k]; };
  if (down(top) < threshold) return std::nullopt;
  for (std::size_t k = top; k-- > 0;) {
    if (down(k) < threshold) {
      const double u0 = down(k), u1 = down(k + 1);
      const double w = (threshold - u0) / (u1 - u0);
      return grid.centre(k) + w * grid.thickness;
    }
  }
  return 0.0;
}

CompressionResult analyze_compression(const RunRecord& run, const FrontOptions& options) {
  CompressionResult out;
  const std::size_t top = top_slice(run);
  const double v_c = run.parameters.piston_speed;
  const double t0 = run.parameters.start_time;
  const double highest =
      top >= options.skip_top ? run.grid.centre(top - options.skip_top) : run.grid.centre(0);
  // The grains on the bottom wall never follow the piston, so the front,
  // interpolated between slice centres, never passes the bottom slice's
  // centre: it has reached the bottom once it is within one slice of it.
  const double bottom = run.grid.centre(0) + run.grid.thickness;
  std::vector<std::size_t> counted;
  for (std::size_t s = 1; s < run.samples.size(); ++s) {
    const Sample& sample = run.samples[s];
    const std::optional<double> y =
        front_height(sample.mean_vertical_velocity, run.grid, top, v_c, options.velocity_fraction);
    if (!y) continue;
    if (*y <= bottom) break;  // reached the bottom: reflections follow
    // A front that jumps up by more than a slice is the reflection's.
    if (!out.front_height.empty() && *y > out.front_height.back() + run.grid.thickness) break;
    if (*y > highest) continue;
    out.front_time.push_back(sample.time - t0);
    out.front_height.push_back(*y);
    counted.push_back(s);
  }
  out.wave_speed = out.wave_speed_sd = kNaN;
  if (out.front_time.size() >= std::max<std::size_t>(options.min_samples, 2)) {
    const LinearFit fit = linear_fit(out.front_time, out.front_height);
    out.wave_speed = -fit.slope;
    out.wave_speed_sd = fit.slope_sd;
  }
  // (sigma_xx + sigma_zz) / 2
  const auto horizontal = [](const Tensor& sigma) { return 0.5 * (sigma(0, 0) + sigma(2, 2)); };
  double sum = 0.0, sum2 = 0.0, horizontal_sum = 0.0, horizontal_rise_sum = 0.0;
  for (std::size_t c = 0; c < counted.size(); ++c) {
    const Sample& sample = run.samples[counted[c]];
    for (std::size_t k = 0; k < top; ++k) {
      if (run.grid.centre(k) <= out.front_height[c] + options.behind_front * run.grid.thickness) {
        continue;
      }
      const double pyy = sample.stress[k](1, 1);
      sum += pyy;
      sum2 += pyy * pyy;
      const double h = horizontal(sample.stress[k]);
      horizontal_sum += h;
      horizontal_rise_sum += h - horizontal(run.samples.front().stress[k]);
      ++out.stable_cells;
    }
  }
  if (out.stable_cells > 0) {
    const double n = static_cast<double>(out.stable_cells);
    out.stable_pressure = sum / n;
    out.stable_pressure_sd =
        std::sqrt(std::max(0.0, sum2 / n - out.stable_pressure * out.stable_pressure));
    out.stable_horizontal_stress = horizontal_sum / n;
    out.induced_horizontal_stress = horizontal_rise_sum / n;
  } else {
    out.stable_pressure = out.stable_pressure_sd = kNaN;
    out.stable_horizontal_stress = out.induced_horizontal_stress = kNaN;
  }
  out.induced_pressure = out.stable_pressure - run.parameters.confining_pressure;
  return out;
}

PulseResult analyze_pulse(const RunRecord& run) {
  PulseResult out;
  const RunParameters& p = run.parameters;
  const std::size_t top = top_slice(run);
  out.travel_distance = run.grid.centre(top) - run.grid.centre(0);
  out.impactor_energy = 0.5 * p.piston_mass * p.piston_speed * p.piston_speed;
  out.impactor_energy_per_area = out.impactor_energy / p.box_area;
  out.impactor_momentum_per_area = p.piston_mass * p.piston_speed / p.box_area;
  out.peak_speed = kNaN;
  if (run.samples.size() < 3) return out;
  for (const Sample& sample : run.samples) {
    std::size_t best = 0;
    for (std::size_t k = 1; k <= top; ++k) {
      if (sample.kinetic_energy(k) > sample.kinetic_energy(best)) best = k;
    }
    out.peak_time.push_back(sample.time - p.start_time);
    out.peak_height.push_back(run.grid.centre(best));
  }
  std::size_t arrival = 1;
  for (std::size_t s = 1; s < run.samples.size(); ++s) {
    if (run.samples[s].kinetic_energy(0) > run.samples[arrival].kinetic_energy(0)) arrival = s;
  }
  out.arrived = arrival + 1 < run.samples.size() &&
                run.samples[arrival].kinetic_energy(0) > run.samples[0].kinetic_energy(0);
  const double baseline = run.samples[0].grain_kinetic_energy();
  for (std::size_t s = 0; s <= arrival; ++s) {
    out.grain_energy_max =
        std::max(out.grain_energy_max, run.samples[s].grain_kinetic_energy() - baseline);
  }
  out.grain_energy_at_arrival = run.samples[arrival].grain_kinetic_energy() - baseline;
  out.arrival_time = run.samples[arrival].time - p.start_time;
  if (out.arrived && out.arrival_time > 0.0) {
    out.peak_speed = out.travel_distance / out.arrival_time;
  }
  out.loss_vs_grains =
      out.grain_energy_max > 0.0 ? 1.0 - out.grain_energy_at_arrival / out.grain_energy_max : kNaN;
  out.loss_vs_impactor =
      out.impactor_energy > 0.0 ? 1.0 - out.grain_energy_at_arrival / out.impactor_energy : kNaN;
  return out;
}

}  // namespace impact::dem::experiments
