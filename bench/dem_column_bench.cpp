// The cost of one DEM step of the paper's granular column: 3120 spheres,
// diameters uniform in 2-3 cm, 15 x 15 cm periodic box, settled under
// ~1 kPa on a free piston, no gravity, dt = 2e-7 s (Sanchez, Scheeres &
// Quillen 2022). The bed is the checkpoint data/dem/column_1kPa.h5 made by
// dem_prepare_bed (see data/dem/README.md); IMPACT_DEM_BED overrides it.
//
// Counters: ns_per_particle_step (wall time per sphere per step) and
// threads (the OpenMP threads of the entry). Entries for 1 and 2 threads, for
// the bed at rest (BM_ColumnStep, the figure) and carrying a pulse
// (BM_ColumnPulse).
#include <benchmark/benchmark.h>

#include <chrono>
#include <cstdlib>
#include <string>

#include "impact/dem/checkpoint.hpp"

namespace {

std::string bed_path() {
  const char* env = std::getenv("IMPACT_DEM_BED");
  return env ? std::string(env) : std::string(IMPACT_DATA_DIR) + "/dem/column_1kPa.h5";
}

// Times sim.run(200) per iteration and reports the counters.
void time_steps(benchmark::State& state, impact::dem::Simulation& sim) {
  constexpr int kStepsPerIteration = 200;
  sim.run(20);  // warm the caches and the OpenMP team
  double seconds = 0.0;
  for (auto _ : state) {
    const auto start = std::chrono::steady_clock::now();
    sim.run(kStepsPerIteration);
    const std::chrono::duration<double> elapsed = std::chrono::steady_clock::now() - start;
    state.SetIterationTime(elapsed.count());
    seconds += elapsed.count();
  }
  const double particle_steps = static_cast<double>(state.iterations()) * kStepsPerIteration *
                                static_cast<double>(sim.spheres().size());
  state.counters["ns_per_particle_step"] = 1e9 * seconds / particle_steps;
  state.counters["threads"] = sim.threads();
  state.counters["spheres"] = static_cast<double>(sim.spheres().size());
  state.counters["pairs"] = static_cast<double>(sim.neighbor_list().pairs().size());
  state.counters["near_pairs"] = static_cast<double>(sim.neighbor_list().near().size());
  state.counters["contacts"] = static_cast<double>(sim.contacts().size());
}

// The settled bed at rest (the benchmark).
void BM_ColumnStep(benchmark::State& state) {
  impact::dem::Simulation sim =
      impact::dem::load_checkpoint(bed_path(), static_cast<int>(state.range(0)));
  sim.set_time_step(2e-7);
  time_steps(state, sim);
}

// The same bed carrying a pulse: the piston is given 1 m/s downwards (the
// paper's compression runs), so grains move and the near list is wider.
void BM_ColumnPulse(benchmark::State& state) {
  impact::dem::Simulation sim =
      impact::dem::load_checkpoint(bed_path(), static_cast<int>(state.range(0)));
  sim.set_time_step(2e-7);
  sim.kick_piston(-1.0);
  time_steps(state, sim);
}

BENCHMARK(BM_ColumnStep)
    ->Arg(1)
    ->Arg(2)
    ->UseManualTime()
    ->Unit(benchmark::kMillisecond)
    ->MinTime(2.0);
BENCHMARK(BM_ColumnPulse)
    ->Arg(1)
    ->Arg(2)
    ->UseManualTime()
    ->Unit(benchmark::kMillisecond)
    ->MinTime(2.0);

}  // namespace

BENCHMARK_MAIN();
