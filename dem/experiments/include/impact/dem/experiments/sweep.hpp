// A study as a file, and the runner that does what is missing.
//
// A sweep file (TOML; data/dem/sanchez2022_sweep.toml lists the paper's
// study of Sanchez, Scheeres & Quillen 2022) has:
//   [sweep]        id, description, samples_dir, runs_dir, summary, calibration
//                  (paths relative to the directory `impact dem sweep` runs in)
//   [preparation]  count, diameter_min_m, diameter_max_m, box_m,
//                  piston_thickness_m, piston_density_kg_m3, seed,
//                  initial_speed_m_s, pressures_pa = [...], settle_friction,
//                  settle_restitution, settle_drag_kg_s,
//                  low_pressure_time_step_s, high_pressure_time_step_s,
//                  kinetic_energy_per_sphere_j, force_tolerance,
//                  min_stage_time_s, max_stage_time_s, max_fall_time_s,
//                  relax_time_s, piston_drag_kg_s               (all optional)
//   [material]     youngs_modulus_pa, poisson_ratio, density_kg_m3, friction,
//                  tangential_stiffness_ratio, reference_speed_m_s,
//                  damping ("hertz-sqrt" | "tsuji")               (optional)
//   [run]          time_step_s, restitution, sample_interval_s,
//                  slice_thickness_m, checkpoint_every_s, peak_law_pressure_pa
//   [[experiment]] kind = "compression" | "pulse", pressures_pa = [...],
//                  speeds_m_s = [...], piston_thickness_m = [...] (optional,
//                  default the sample's), duration_s
// Every (pressure, speed, thickness) of an [[experiment]] is one run, named
// <kind>_P<pressure>_v<speed>[_h<thickness>]; a run listed twice is run
// once. Unknown keys are refused.
//
// run_sweep prepares the samples if any is missing (preparation.hpp), then
// runs every experiment whose run file is not complete, each resuming from
// its own resume point (experiment.hpp), so that an interrupted sweep
// continues where it stopped; then it writes the summary CSV
// (summary.hpp) and, if the runs allow every fit, the calibration
// (calibration_writer.hpp). Runs go one after another, each on `threads`
// OpenMP threads (the engine's threads within a run). A progress line (run,
// simulated time, steps per second, ETA of the run and of the sweep) is
// redrawn on stderr.
//
// Runs in parallel: several worker processes (`impact dem sweep --jobs N`
// starts them) share the list through claim files: a worker runs a run only
// after creating <run>.h5.claim exclusively (O_CREAT | O_EXCL), so each run
// is done by one worker, the next free worker takes the next run (the runs'
// lengths differ by 2x), and a run's result does not depend on which worker
// did it (the engine is deterministic). Workers print a progress line per
// minute instead of redrawing one, and leave the summary to the parent.
// A worker never prepares samples: it skips the runs whose sample is not
// there yet, so workers can start while a preparation is still running.
// Claims left by an interrupted sweep are removed by clear_claims before
// workers start. Separate processes rather than threads: the HDF5 library
// Debian ships is not thread-safe, and one-thread processes lose nothing to
// barriers when the other core is busy (docs/dem-reproduction.md).
#pragma once

#include <functional>
#include <iosfwd>
#include <string>
#include <vector>

#include "impact/dem/experiments/analysis.hpp"
#include "impact/dem/experiments/experiment.hpp"
#include "impact/dem/experiments/preparation.hpp"
#include "impact/support/provenance.hpp"

namespace impact::dem::experiments {

struct SweepRun {
  double pressure = 0.0;  // confining pressure of the sample it starts from [Pa]
  ExperimentSpec spec;
};

struct Sweep {
  std::string file;
  std::string id, description;
  std::string samples_dir, runs_dir, summary_path, calibration_path;
  PreparationSpec preparation;
  std::vector<SweepRun> runs;
  double peak_law_pressure = 10.0;
};

Sweep load_sweep(const std::string& path);

// Only the [preparation], [material] and [run] tables of a sweep file (what
// `impact dem prepare` needs); the other tables are not checked.
PreparationSpec load_preparation(const std::string& path);

struct SweepOptions {
  int threads = 0;            // OpenMP threads per run (0: default)
  bool dry_run = false;       // list what would run, run nothing
  std::size_t max_runs = 0;   // stop after this many runs (0: all)
  bool worker = false;        // claim runs (see above); no summary, line-per-minute progress
  bool write_outputs = true;  // write the summary and calibration at the end
};

// Returns the number of runs done by this call.
std::size_t run_sweep(const Sweep& sweep, const SweepOptions& options, const Provenance& provenance,
                      std::ostream& log);

// Prepares the samples if any is missing (what run_sweep does first);
// returns whether it had to.
bool prepare_sweep_samples(const Sweep& sweep, int threads, const Provenance& provenance,
                           std::ostream& log);

// Removes the claim files of the sweep's runs whose worker (the process id
// the claim holds) no longer runs; returns how many it removed.
std::size_t clear_claims(const Sweep& sweep);

// The summary CSV of every complete run and, once all are complete, the
// calibration (what run_sweep does last).
void write_sweep_outputs(const Sweep& sweep, const Provenance& provenance, std::ostream& log);

// Output file of a run.
std::string run_path(const Sweep& sweep, const SweepRun& run);

}  // namespace impact::dem::experiments
