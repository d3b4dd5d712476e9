// The experiments: a constant-velocity compression or a pulse from the
// piston, measured every sample interval in slices.
//
// Sanchez, Scheeres & Quillen 2022, "Simulation Code and Setup" and
// "Results": from a prepared sample (preparation.hpp, already relaxed for
// the paper's 0.5 s), with restitution 0.5 and dt = 2e-7 s, "the piston is
// given a vertical velocity (downwards ...). This velocity will be either
// constant, in order to calculate the sound speed in the medium, or
// instantaneous (as a pulse), to study the attenuation". Compressions hold
// the piston at v_c in {0.001 ... 5} m/s and record 0.015 s; pulses give it
// an instantaneous downward speed in {0.01 ... 5} m/s, after which it is
// free under the confining force, and record 0.03 s; the impactor
// experiments are pulses at 10 Pa with a 4, 8 or 16 cm piston
// (Simulation::set_piston_slab; without gravity the settled state does not
// depend on the piston's mass, so no new settling is needed). Data every 5e-5 s
// (measurement.hpp), the first sample at the wave's start.
//
// Long runs resume: every `checkpoint_every` wall-clock seconds the engine
// state goes to OUTPUT.state.h5 (dem/checkpoint.hpp) and the samples so far
// to OUTPUT.partial (a run file with complete = 0); a later call with the
// same output continues from them, bitwise as if uninterrupted (the engine
// restarts bitwise), and removes them when the run file is written.
#pragma once

#include <functional>
#include <string>

#include "impact/dem/experiments/run_file.hpp"
#include "impact/dem/simulation.hpp"
#include "impact/dem/system.hpp"
#include "impact/support/provenance.hpp"

namespace impact::dem::experiments {

enum class ExperimentKind { kCompression, kPulse };

// "compression" / "pulse"; InputError for anything else.
ExperimentKind parse_kind(const std::string& text);
std::string to_string(ExperimentKind kind);

struct ExperimentSpec {
  std::string id;
  ExperimentKind kind = ExperimentKind::kCompression;
  double piston_speed = 0.1;        // downward speed [m/s], > 0
  double piston_thickness = 0.0;    // [m]; 0 keeps the sample's (4 cm)
  double duration = 0.015;          // recorded after the start [s]
  double sample_interval = 5e-5;    // [s]
  double slice_thickness = 0.05;    // [m]
  double time_step = 2e-7;          // [s]
  double restitution = 0.5;         // at the engine's reference speed
  int threads = 0;                  // OpenMP threads (0: default)
  double checkpoint_every = 600.0;  // wall-clock seconds between resume points (0: never)
  std::size_t pause_after = 0;      // leave a resume point and return after this many new
                                    // samples (0: run to the end); for budgets and tests
};

struct Progress {
  std::string id;
  double simulated = 0.0;  // since the start [s]
  double duration = 0.0;   // [s]
  double steps_per_second = 0.0;
  double eta_seconds = 0.0;  // wall-clock, this run
};

// InputError unless `spec` describes a run: piston speed positive and
// finite, piston thickness >= 0, duration and sample interval positive, time
// step positive and at most the sample interval, restitution in (0, 1]. (The
// slice thickness is checked where the slices are made, SliceGrid::covering.)
// run_experiment calls it first; so does the LAMMPS exporter (dem/lammps/).
void validate_experiment(const ExperimentSpec& spec);

// The parameters a run file records for `spec` started from `sample` (the
// checkpoint's path), whose state is `system` with `params`: the spec's id,
// kind, speed, time step, restitution, duration, sample interval and slice
// thickness; the piston as the spec sets it (its thickness when > 0, the
// system's density), its mass and the confining pressure of its applied
// force; the box area, sphere count, start time and piston height of
// `system`; the rest of the contact law and the material of `params`. Used
// by run_experiment and by the LAMMPS exporter (dem/lammps/), so that both
// run files say the same.
RunParameters run_parameters(const ExperimentSpec& spec, const std::string& sample,
                             const System& system, const SimulationParams& params);

// Runs `spec` from the sample checkpoint and writes the run file `output`
// (and returns its record). `progress` is called about once per second.
// With spec.pause_after the call may return an incomplete record (complete
// = false) after leaving a resume point; calling again continues.
RunRecord run_experiment(const std::string& sample, const ExperimentSpec& spec,
                         const std::string& output, const Provenance& provenance,
                         const std::function<void(const Progress&)>& progress = {});

}  // namespace impact::dem::experiments
