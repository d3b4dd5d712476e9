// What a run measures: the compression front and its speed v_w, the stable
// pressure P_s behind it, the speed U_p of a pulse's kinetic-energy peak and
// the energy lost on the way.
//
// Compressions (Sanchez, Scheeres & Quillen 2022, "Constant Velocity
// Compression"). "We define a wave in terms of the spatial distribution of
// the kinetic energy of the particles and its transmission in terms of the
// position of the wavefront." The front criterion used here: grains behind
// a compression front move with the piston, those ahead are at rest, so at
// each sample the front is where the slices' mean vertical velocity, going
// down from the piston, first drops below `velocity_fraction` (1/2) of the
// piston speed v_c, interpolated linearly between slice centres (slices
// with 5 cm resolution; the fraction puts the front at the middle of its
// rise). Samples count while the front lies between the centre of the
// bottom slice and the centre of the slice `skip_top` slices below the top
// one (the start-up next to the piston is left out) and until the front
// first comes within one slice of the bottom slice's centre (the grains on
// the wall do not follow the piston, so the interpolated front never passes
// that centre) or jumps up by more than a slice between samples (later
// samples see the reflection). v_w is
// minus the slope of a least-squares line through the front heights
// against time, its uncertainty the slope's standard error.
// "Once the wavefront has passed, P_yy stops changing ... a 'stable
// pressure' (P_s) as an average of the P_yy component of the stress tensor
// of each slice in which the pressure has stabilised": P_s here is the mean
// of P_yy over every (sample, slice) of the counted samples whose slice
// centre lies more than `behind_front` slice thicknesses above the front
// (the stress has risen and stopped changing there), the top slice (whose
// volume the piston changes) excluded; its uncertainty is their standard
// deviation. P_i = P_s - P_c with P_c the nominal confining pressure.
// The paper's P_i could also be read as a hydrostatic pressure (trace / 3),
// in two ways (docs/dem-reproduction.md, "Induced pressure"). For them, H_s
// is the mean horizontal stress (sigma_xx + sigma_zz) / 2 over the same
// cells as P_s, and dH the mean over those cells of each cell's value less
// its slice's value at the first sample (before the piston moves): the rise
// of trace / 3 behind the front is (P_i + 2 dH) / 3, and trace / 3 behind
// the front less the confining pressure is (P_s + 2 H_s) / 3 - P_c.
//
// Pulses ("Transmission of a Pulse"): "we will be measuring the time that it
// takes for the peak of the wave to travel between the centre of the 36th
// slice and the centre of the 1st slice from the bottom ... The peak is said
// to be initiated its travel at t=0.5 s and it is said to have arrived to the
// last slice at the bottom of the container at the instant at which the
// kinetic energy of that slice has reached a peak." For the paper's 1.77 m
// column the 36th slice is the top one, the highest slice holding sphere
// centres (1.75-1.80 m); for any column height this is generalised to "from
// the top slice to the bottom slice": U_p = (centre(top) - centre(bottom)) /
// (t_peak - t_start), t_peak the sample at which the bottom slice's kinetic
// energy is largest. The peak counts as arrived only if that maximum is not
// the last sample. The energy lost by then ("the difference between the
// maximum amount of energy that was transmitted to the grains due to the
// impact and the amount that the grains have at the moment the peak of the
// wave arrives at the bottom"), as a fraction of that maximum, and as a
// fraction of the impactor's kinetic energy (1/2 m_piston v^2) for the
// second reading; grain energies are the kinetic energy (translational plus
// rotational) of all grains minus their energy at the start. The impactor's
// energy and momentum per unit area E* = m v^2 / (2 A), M* = m v / A.
#pragma once

#include <optional>
#include <vector>

#include "impact/dem/experiments/run_file.hpp"

namespace impact::dem::experiments {

struct FrontOptions {
  double velocity_fraction = 0.5;  // of v_c
  std::size_t skip_top = 1;        // slices below the top one before samples count
  double behind_front = 1.0;       // slice thicknesses between the front and a P_s cell
  std::size_t min_samples = 3;     // for a front speed
};

// The top slice of a run: the highest slice holding sphere centres at the
// start (the slice of the piston's plane when the first sample is empty).
std::size_t top_slice(const RunRecord& run);

// The front height in one velocity profile (mean_vy per slice, slices 0 ...
// top), or nullopt when even the top slice is below the threshold. Returns
// 0 (the wall) once every slice moves.
std::optional<double> front_height(const std::vector<double>& mean_vertical_velocity,
                                   const SliceGrid& grid, std::size_t top, double piston_speed,
                                   double velocity_fraction);

struct CompressionResult {
  std::vector<double> front_time;    // since the start [s], counted samples
  std::vector<double> front_height;  // [m]
  double wave_speed = 0.0;           // v_w [m/s], NaN without enough samples
  double wave_speed_sd = 0.0;
  double stable_pressure = 0.0;  // P_s [Pa], NaN without cells
  double stable_pressure_sd = 0.0;
  double induced_pressure = 0.0;           // P_i = P_s - P_c [Pa]
  double stable_horizontal_stress = 0.0;   // H_s [Pa], NaN without cells
  double induced_horizontal_stress = 0.0;  // dH [Pa], NaN without cells
  std::size_t stable_cells = 0;
};

CompressionResult analyze_compression(const RunRecord& run, const FrontOptions& options = {});

struct PulseResult {
  bool arrived = false;
  double travel_distance = 0.0;             // centre(top) - centre(bottom) [m]
  double arrival_time = 0.0;                // t_peak - t_start [s]
  double peak_speed = 0.0;                  // U_p [m/s], NaN if not arrived
  double impactor_energy = 0.0;             // 1/2 m v^2 [J]
  double impactor_energy_per_area = 0.0;    // E* [J/m^2]
  double impactor_momentum_per_area = 0.0;  // M* [kg/(m s)]
  double grain_energy_max = 0.0;            // [J], up to the arrival
  double grain_energy_at_arrival = 0.0;     // [J]
  double loss_vs_grains = 0.0;              // 1 - E(t_peak) / E_max
  double loss_vs_impactor = 0.0;            // 1 - E(t_peak) / E_impactor
  std::vector<double> peak_time;            // [s] since the start: the slice of largest KE ...
  std::vector<double> peak_height;          // ... and its centre [m], per sample
};

PulseResult analyze_pulse(const RunRecord& run);

}  // namespace impact::dem::experiments
