// Sample preparation: one settled column per confining pressure, all from
// the same granular system.
//
// Sanchez, Scheeres & Quillen 2022, "Simulation Code and Setup": 3120
// spheres, 2-3 cm in diameter (uniform), in a 15 x 15 cm periodic box; the
// grains settle under Earth's gravity with a restitution of 0.1; "the moving
// top is placed on the surface of the grains and the system is allowed to
// settle again"; "the weight of the entire system is calculated, gravity is
// set to zero and a force equal to that weight is applied to the moving
// top"; "the force on the moving top is diminished by one order of
// magnitude and the system is allowed the settle for as many times as
// needed to reach the desired confining pressure", with a Stokes-like drag;
// dt = 2e-6 s for P <= 2500 Pa and 1e-6 s otherwise; "all simulations are
// done with exactly the same granular system up to this point"; the wave
// starts 0.5 s after settling.
//
// Here: stages 1-3 are the engine's prepare_column (dem/column.hpp; it puts
// the spheres on a body-centred lattice, d_max apart, instead of the paper's
// HCP lattice 2.1 d_max apart, which only makes the fall longer), each
// stage then finished with settling.hpp's criterion. The pressures are
// visited from the highest down in one chain: from the current piston
// force, the next force is max(target, force / 10) until the target is
// reached, settling at each, and the settled state at each target is kept;
// a target above the column's weight (50 kPa > ~37 kPa for the paper's
// column) is reached by raising the force directly. Each kept state is then
// relaxed for `relax_time` at the run parameters (restitution 0.5, run
// friction, no drag) - the paper's 0.5 s between settling and the wave -
// at the preparation's time step for that pressure (2e-6 or 1e-6 s; the
// run's 2e-7 s would cost ten times more for a state that does not move),
// and saved as an engine checkpoint (sample_<P>Pa.h5) that experiments start
// from; before the relaxation every sphere's velocity and spin are set to
// zero (what is left is rattlers' spin, which no drag removes). The
// packing's filling fraction and height are reported for each.
// The chain is resumable: each settled state is also kept as
// chain_<P>Pa.h5 (before the relaxation), and a later call continues from
// the lowest-pressure chain state on disk, relaxing whatever sample is
// missing; the settling outcome is stored as root attributes of both files.
// Friction makes settled packings looser than the paper's 0.64; grains can
// settle with their own friction (`settle_friction`, 0 gives random close
// packing, ~0.64), restored to the run value before the relaxation
// (Simulation::set_friction keeps the tangential springs).
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "impact/dem/column.hpp"
#include "impact/dem/experiments/settling.hpp"
#include "impact/dem/simulation.hpp"
#include "impact/support/provenance.hpp"

namespace impact::dem::experiments {

struct PreparationSpec {
  ColumnSpec column;  // count, diameters, box, piston, seed, stages 1-3
  std::vector<double> pressures{0.1, 1.0, 10.0, 100.0, 1000.0, 10000.0, 50000.0};  // [Pa]
  double settle_friction = 0.0;            // mu while settling; run friction afterwards
  double low_pressure_time_step = 2e-6;    // dt for P <= time_step_pressure_limit [s]
  double high_pressure_time_step = 1e-6;   // dt above it [s]
  double time_step_pressure_limit = 2500;  // [Pa]
  SettleCriterion criterion;               // ends every settling stage
  double relax_time = 0.5;                 // at run parameters before the wave [s]
  SimulationParams run;                    // material, contact law (e = 0.5), run dt, threads
};

struct PreparedSample {
  double pressure = 0.0;                // nominal confining pressure [Pa]
  std::string path;                     // checkpoint
  double bottom_pressure = 0.0;         // measured on the bottom wall [Pa]
  double piston_pressure = 0.0;         // measured on the piston [Pa]
  double deviation = 0.0;               // max relative deviation of the two from nominal
  double height = 0.0;                  // piston contact plane [m]
  double filling_fraction = 0.0;        // sphere volume / (area * height)
  SettleResult settling;                // of the last settling stage
  double relaxed_kinetic_energy = 0.0;  // per sphere after relax_time [J]
};

// File name of the sample at `pressure` in `dir`: dir/sample_<P>Pa.h5.
std::string sample_path(const std::string& dir, double pressure);

// Sphere volume over the volume under the piston.
double filling_fraction(const Simulation& simulation);

// Prepares every pressure of `spec` into `dir` (created if needed; resuming
// what an earlier call left there), writes dir/samples.csv (one row per
// sample), and returns the samples. `log`
// receives one line per stage.
std::vector<PreparedSample> prepare_samples(
    const PreparationSpec& spec, const std::string& dir, const Provenance& provenance,
    const std::function<void(const std::string&)>& log = {});

}  // namespace impact::dem::experiments
