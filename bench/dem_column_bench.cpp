// The cost of one DEM step of the paper's granular column: 3120 spheres,
// diameters uniform in 2-3 cm, 15 x 15 cm periodic box, settled under
// ~1 kPa on a free piston, no gravity, dt = 2e-7 s (Sanchez, Scheeres &
// Quillen 2022). The bed is the checkpoint data/dem/column_1kPa.h5 made by
// dem_prepare_bed (see data/dem/README.md); IMPACT_DEM_BED overrides it.
//
// Counters: ns_per_particle_step (wall time per sphere per step) and
// threads (the OpenMP threads of the entry). Entries for 1 and 2 threads, for
// the bed at rest (BM_ColumnStep, the figure) and carrying a pulse
// (BM_ColumnPulse). BM_ColumnSpeedup steps two copies of the bed at rest,
// one on 1 thread and one on the entry's threads, in turns within each
// iteration, so that a drift in the machine's speed (a shared VM's vCPUs
// drift by tens of per cent within minutes, and not together: README,
// "Performance") falls on both alike; its counter speedup is the ratio of
// their times, the second figure, with ns_per_particle_step_1 and
// ns_per_particle_step the two costs. That ratio also carries the ratio of
// the speeds of the vCPU the 1-thread copy ran on and of the other, which on
// a shared VM drift apart by up to 35% for minutes at a time:
// BM_ColumnEfficiency pins each thread of the team to one CPU, steps a
// 1-thread copy on each CPU in turn and then the team's copy, and reports
// efficiency, the team's speed over the CPUs' 1-thread speeds added, and
// equal_core_speedup, threads x efficiency: the speed-up the team would have
// on CPUs of one speed.
#include <benchmark/benchmark.h>
#include <omp.h>
#include <sched.h>

#include <chrono>
#include <cstdlib>
#include <memory>
#include <string>
#include <vector>

#include "impact/dem/checkpoint.hpp"

namespace {

std::string bed_path() {
  const char* env = std::getenv("IMPACT_DEM_BED");
  return env ? std::string(env) : std::string(IMPACT_DATA_DIR) + "/dem/column_1kPa.h5";
}

// The bed with the paper's run time step, on `threads` OpenMP threads.
impact::dem::Simulation bed(int threads) {
  impact::dem::Simulation sim = impact::dem::load_checkpoint(bed_path(), threads);
  sim.set_time_step(2e-7);
  return sim;
}

constexpr int kStepsPerIteration = 200;

// The wall time of sim.run(kStepsPerIteration) [s].
double timed_run(impact::dem::Simulation& sim) {
  const auto start = std::chrono::steady_clock::now();
  sim.run(kStepsPerIteration);
  const std::chrono::duration<double> elapsed = std::chrono::steady_clock::now() - start;
  return elapsed.count();
}

// Nanoseconds per sphere per step of `seconds` spent in the state's
// iterations of kStepsPerIteration steps each.
double ns_per_particle_step(const benchmark::State& state, const impact::dem::Simulation& sim,
                            double seconds) {
  const double particle_steps = static_cast<double>(state.iterations()) * kStepsPerIteration *
                                static_cast<double>(sim.spheres().size());
  return 1e9 * seconds / particle_steps;
}

// Times sim.run(kStepsPerIteration) per iteration and reports the counters.
void time_steps(benchmark::State& state, impact::dem::Simulation& sim) {
  sim.run(20);  // warm the caches and the OpenMP team
  double seconds = 0.0;
  for (auto _ : state) {
    const double elapsed = timed_run(sim);
    state.SetIterationTime(elapsed);
    seconds += elapsed;
  }
  state.counters["ns_per_particle_step"] = ns_per_particle_step(state, sim, seconds);
  state.counters["threads"] = sim.threads();
  state.counters["spheres"] = static_cast<double>(sim.spheres().size());
  state.counters["pairs"] = static_cast<double>(sim.neighbor_list().pairs().size());
  state.counters["near_pairs"] = static_cast<double>(sim.neighbor_list().near().size());
  state.counters["contacts"] = static_cast<double>(sim.contacts().size());
}

// The settled bed at rest (the benchmark).
void BM_ColumnStep(benchmark::State& state) {
  impact::dem::Simulation sim = bed(static_cast<int>(state.range(0)));
  time_steps(state, sim);
}

// The same bed carrying a pulse: the piston is given 1 m/s downwards (the
// paper's compression runs), so grains move and the near list is wider.
void BM_ColumnPulse(benchmark::State& state) {
  impact::dem::Simulation sim = bed(static_cast<int>(state.range(0)));
  sim.kick_piston(-1.0);
  time_steps(state, sim);
}

// The bed at rest on 1 thread and on state.range(0) threads, in turns
// (iteration time, which MinTime counts: the second copy's alone).
void BM_ColumnSpeedup(benchmark::State& state) {
  impact::dem::Simulation one = bed(1), team = bed(static_cast<int>(state.range(0)));
  one.run(20);  // warm the caches and the OpenMP team
  team.run(20);
  double one_seconds = 0.0, team_seconds = 0.0;
  bool one_first = true;  // alternated, so that neither copy always follows the other
  for (auto _ : state) {
    if (one_first) one_seconds += timed_run(one);
    const double elapsed = timed_run(team);
    if (!one_first) one_seconds += timed_run(one);
    state.SetIterationTime(elapsed);
    team_seconds += elapsed;
    one_first = !one_first;
  }
  state.counters["ns_per_particle_step_1"] = ns_per_particle_step(state, one, one_seconds);
  state.counters["ns_per_particle_step"] = ns_per_particle_step(state, team, team_seconds);
  state.counters["speedup"] = one_seconds / team_seconds;
  state.counters["threads"] = team.threads();
}

// The CPUs the calling thread may run on.
cpu_set_t allowed_cpus() {
  cpu_set_t set;
  CPU_ZERO(&set);
  if (sched_getaffinity(0, sizeof set, &set) != 0) CPU_ZERO(&set);
  return set;
}

// Sets the affinity of each thread t of a team of `sets.size()` threads to
// sets[t]; false if the team is smaller or a thread's could not be set.
// (GNU libgomp keeps a team's threads, in order, for the next region of the
// same size, so the affinity holds for the simulations' own regions.)
bool set_team_affinity(const std::vector<cpu_set_t>& sets) {
  const int n = static_cast<int>(sets.size());
  int done = 0;
#pragma omp parallel num_threads(n) reduction(+ : done)
  {
    const cpu_set_t& set = sets[static_cast<std::size_t>(omp_get_thread_num())];
    done = sched_setaffinity(0, sizeof set, &set) == 0 ? 1 : 0;
  }
  return done == n;
}

// A team of n threads, thread t pinned to the t-th CPU of `allowed`, for
// the lifetime of this object, which then gives each thread `allowed`
// again; ok() false if that is not possible.
class PinnedTeam {
 public:
  PinnedTeam(std::size_t n, const cpu_set_t& allowed) : allowed_(n, allowed) {
    std::vector<cpu_set_t> pinned;
    for (int c = 0; c < CPU_SETSIZE && pinned.size() < n; ++c) {
      if (!CPU_ISSET(c, &allowed)) continue;
      cpu_set_t one;
      CPU_ZERO(&one);
      CPU_SET(c, &one);
      pinned.push_back(one);
    }
    ok_ = pinned.size() == n && set_team_affinity(pinned);
  }
  ~PinnedTeam() { set_team_affinity(allowed_); }
  PinnedTeam(const PinnedTeam&) = delete;
  PinnedTeam& operator=(const PinnedTeam&) = delete;
  bool ok() const { return ok_; }

 private:
  std::vector<cpu_set_t> allowed_;
  bool ok_ = false;
};

// The bed at rest on 1 thread on each of state.range(0) CPUs in turn, then
// on a team of that many threads pinned one per CPU (iteration time: the
// team's copy's alone).
void BM_ColumnEfficiency(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  const PinnedTeam pinned(n, allowed_cpus());
  if (!pinned.ok()) {
    state.SkipWithError("cannot pin the threads one per CPU (fewer CPUs than threads?)");
    return;
  }
  std::vector<std::unique_ptr<impact::dem::Simulation>> ones;
  for (std::size_t t = 0; t < n; ++t) {
    ones.push_back(std::make_unique<impact::dem::Simulation>(bed(1)));
  }
  impact::dem::Simulation team = bed(static_cast<int>(n));
  std::vector<double> one_seconds(n, 0.0);
  // One copy stepped by the team's thread t alone, on CPU t (a Simulation
  // of one thread inside a parallel region runs on the calling thread).
  const auto on_cpu = [&](std::size_t t, auto&& work) {
#pragma omp parallel num_threads(static_cast <int>(n))
    if (static_cast<std::size_t>(omp_get_thread_num()) == t) work();
  };
  for (std::size_t t = 0; t < n; ++t) on_cpu(t, [&] { ones[t]->run(20); });
  team.run(20);
  double team_seconds = 0.0;
  for (auto _ : state) {
    for (std::size_t t = 0; t < n; ++t) on_cpu(t, [&] { one_seconds[t] += timed_run(*ones[t]); });
    const double elapsed = timed_run(team);
    state.SetIterationTime(elapsed);
    team_seconds += elapsed;
  }
  double one_speeds = 0.0;  // the CPUs' 1-thread speeds added [runs/s]
  for (std::size_t t = 0; t < n; ++t) {
    one_speeds += 1.0 / one_seconds[t];
    state.counters["ns_per_particle_step_cpu" + std::to_string(t)] =
        ns_per_particle_step(state, *ones[t], one_seconds[t]);
  }
  const double efficiency = (1.0 / team_seconds) / one_speeds;
  state.counters["ns_per_particle_step"] = ns_per_particle_step(state, team, team_seconds);
  state.counters["efficiency"] = efficiency;
  state.counters["equal_core_speedup"] = static_cast<double>(n) * efficiency;
  state.counters["threads"] = team.threads();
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
BENCHMARK(BM_ColumnSpeedup)->Arg(2)->UseManualTime()->Unit(benchmark::kMillisecond)->MinTime(4.0);
BENCHMARK(BM_ColumnEfficiency)
    ->Arg(2)
    ->UseManualTime()
    ->Unit(benchmark::kMillisecond)
    ->MinTime(2.0);

}  // namespace

BENCHMARK_MAIN();
