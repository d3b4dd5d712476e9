// `impact dem`: the DEM piston experiments of Sanchez, Scheeres & Quillen
// 2022 on this project's engine (dem/experiments/): prepare samples, run one
// experiment, analyze runs, calibrate the estimator from them, or run a
// whole sweep. docs/dem-reproduction.md describes the study.
#include <spawn.h>
#include <sys/wait.h>

#include <cerrno>
#include <csignal>

#include <cstring>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <memory>

#include "command_registry.hpp"
#include "commands.hpp"
#include "dem_lammps.hpp"
#include "dem_options.hpp"
#include "impact/dem/experiments/calibration_writer.hpp"
#include "impact/dem/experiments/experiment.hpp"
#include "impact/dem/experiments/preparation.hpp"
#include "impact/dem/experiments/summary.hpp"
#include "impact/dem/experiments/sweep.hpp"
#include "impact/scaling/calibration.hpp"
#include "impact/support/error.hpp"

extern char** environ;

namespace impact::app {

namespace {

namespace ex = impact::dem::experiments;

// --- prepare -----------------------------------------------------------------

struct PrepareOptions {
  std::string config;
  std::string output_dir = "runs/dem/samples";
  int threads = 0;
};

void run_prepare(const PrepareOptions& options) {
  ex::PreparationSpec spec = ex::load_preparation(options.config);
  spec.run.threads = options.threads;
  Provenance provenance = dem_provenance();
  provenance.inputs.emplace_back("config", options.config);
  const std::vector<ex::PreparedSample> samples =
      ex::prepare_samples(spec, options.output_dir, provenance, [](const std::string& line) {
        std::cerr << line << "\n" << std::flush;
      });
  std::cout << "pressure_pa  bottom_pa  piston_pa  deviation  height_m  filling  settled  file\n";
  for (const ex::PreparedSample& s : samples) {
    std::cout << std::setw(11) << s.pressure << "  " << std::setw(9) << s.bottom_pressure << "  "
              << std::setw(9) << s.piston_pressure << "  " << std::setw(9) << s.deviation << "  "
              << std::setw(8) << s.height << "  " << std::setw(7) << s.filling_fraction << "  "
              << std::setw(7) << (s.settling.settled ? "yes" : "NO") << "  " << s.path << "\n";
  }
  std::cout << "wrote " << options.output_dir << "/samples.csv\n";
}

void setup_prepare(CLI::App& parent) {
  auto options = std::make_shared<PrepareOptions>();
  CLI::App* command = parent.add_subcommand(
      "prepare",
      "Settle one column per confining pressure, all from the same granular system (the paper's "
      "protocol), and save each as an engine checkpoint sample_<P>Pa.h5 with samples.csv.");
  command
      ->add_option("config", options->config,
                   "Sweep TOML file; its [preparation], [material] and [run] tables are used")
      ->required();
  command->add_option("--output-dir", options->output_dir, "Folder for the samples")
      ->capture_default_str();
  command->add_option("--threads", options->threads, "OpenMP threads (0: default)");
  command->callback([options]() { run_prepare(*options); });
}

// --- run ---------------------------------------------------------------------

struct RunOptions {
  std::string sample, output, kind = "compression";
  ex::ExperimentSpec spec;
};

void print_progress(const ex::Progress& p) {
  std::cerr << "\r" << p.id << "  t = " << std::fixed << std::setprecision(4) << p.simulated << "/"
            << p.duration << " s  " << std::setprecision(0) << p.steps_per_second
            << " steps/s  ETA " << p.eta_seconds << " s   " << std::defaultfloat << std::flush;
}

void run_run(RunOptions options) {
  options.spec.kind = ex::parse_kind(options.kind);
  if (options.spec.id.empty()) options.spec.id = std::filesystem::path(options.output).stem();
  Provenance provenance = dem_provenance();
  provenance.inputs.emplace_back("sample", options.sample);
  const ex::RunRecord record =
      ex::run_experiment(options.sample, options.spec, options.output, provenance, print_progress);
  std::cerr << "\n";
  print_run(record, options.output);
}

void setup_run(CLI::App& parent) {
  auto options = std::make_shared<RunOptions>();
  CLI::App* command = parent.add_subcommand(
      "run",
      "One experiment from a prepared sample: a constant-velocity compression or a pulse, "
      "measured in slices every sample interval into an HDF5 run file (resumable).");
  ex::ExperimentSpec& s = options->spec;
  command->add_option("--sample", options->sample, "Sample checkpoint (impact dem prepare)")
      ->required();
  command->add_option("--output", options->output, "Run file to write (.h5)")->required();
  command->add_option("--kind", options->kind, "compression or pulse")->capture_default_str();
  add_experiment_options(*command, s);
  command
      ->add_option("--checkpoint-every", s.checkpoint_every,
                   "Wall-clock seconds between resume points (0: none)")
      ->capture_default_str();
  command->add_option("--threads", s.threads, "OpenMP threads (0: default)");
  command->add_option("--id", s.id, "Run id (default: the output's name)");
  command->callback([options]() { run_run(*options); });
}

// --- analyze -----------------------------------------------------------------

struct AnalyzeOptions {
  std::vector<std::string> runs;
  std::string summary;
};

std::vector<ex::RunSummary> summarise_files(const std::vector<std::string>& inputs) {
  std::vector<std::string> files;
  for (const std::string& input : inputs) {
    if (std::filesystem::is_directory(input)) {
      for (const auto& entry : std::filesystem::directory_iterator(input)) {
        if (entry.path().extension() == ".h5" && ex::is_complete_run(entry.path().string())) {
          files.push_back(entry.path().string());
        }
      }
    } else {
      files.push_back(input);
    }
  }
  std::sort(files.begin(), files.end());
  std::vector<ex::RunSummary> rows;
  for (const std::string& file : files) rows.push_back(ex::summarise_run(ex::read_run(file), file));
  return rows;
}

void run_analyze(const AnalyzeOptions& options) {
  const std::vector<ex::RunSummary> rows = summarise_files(options.runs);
  std::cout << std::left << std::setw(34) << "id" << std::right << std::setw(10) << "P_c_Pa"
            << std::setw(9) << "v_m_s" << std::setw(10) << "v_w_m_s" << std::setw(11) << "P_s_Pa"
            << std::setw(11) << "P_i_Pa" << std::setw(10) << "U_p_m_s" << std::setw(10) << "loss_g"
            << std::setw(10) << "loss_imp"
            << "\n";
  for (const ex::RunSummary& r : rows) {
    std::cout << std::left << std::setw(34) << r.id << std::right << std::setprecision(4)
              << std::setw(10) << r.confining_pressure << std::setw(9) << r.piston_speed
              << std::setw(10) << r.wave_speed << std::setw(11) << r.stable_pressure
              << std::setw(11) << r.induced_pressure << std::setw(10) << r.peak_speed
              << std::setw(10) << r.loss_vs_grains << std::setw(10) << r.loss_vs_impactor << "\n";
  }
  if (!options.summary.empty()) {
    ex::write_summary_csv(options.summary, rows, dem_provenance());
    std::cout << "wrote " << options.summary << "\n";
  }
}

void setup_analyze(CLI::App& parent) {
  auto options = std::make_shared<AnalyzeOptions>();
  CLI::App* command = parent.add_subcommand(
      "analyze",
      "Front speed v_w, stable pressure P_s and P_i of compressions; peak speed U_p and energy "
      "lost of pulses; one row per run (files or folders of run files).");
  command->add_option("runs", options->runs, "Run files or folders")->required();
  command->add_option("--summary", options->summary, "Also write the rows to this CSV");
  command->callback([options]() { run_analyze(*options); });
}

// --- calibrate ---------------------------------------------------------------

struct CalibrateOptions {
  std::vector<std::string> runs;
  std::string summary, output;
  ex::CalibrationOptions calibration;
};

void print_fit(const std::string& law, const ex::FitResult& fit) {
  std::cout << law << " (" << fit.points << " points):";
  for (std::size_t k = 0; k < fit.values.size(); ++k) {
    std::cout << "  " << fit.names[k] << " = " << fit.values[k];
    if (!fit.fixed[k]) std::cout << " +- " << fit.sd[k];
    if (fit.at_bound[k]) std::cout << " (at bound)";
  }
  std::cout << "\n";
}

void run_calibrate(CalibrateOptions options) {
  std::vector<ex::RunSummary> rows;
  if (!options.summary.empty()) {
    rows = ex::read_summary_csv(options.summary);
    if (options.calibration.source.empty()) options.calibration.source = options.summary;
  }
  if (!options.runs.empty()) {
    const std::vector<ex::RunSummary> more = summarise_files(options.runs);
    rows.insert(rows.end(), more.begin(), more.end());
    if (options.calibration.source.empty()) {
      for (const std::string& r : options.runs) {
        options.calibration.source += (options.calibration.source.empty() ? "" : ", ") + r;
      }
    }
  }
  require(!rows.empty(), "impact dem calibrate needs --summary CSV or run files/folders");
  const ex::StudyFits fits = ex::fit_study(rows, options.calibration);
  print_fit("v_w = sqrt(a + b P_s^c), c free", fits.wave_speed_free);
  print_fit("v_w = sqrt(a + b P_s^c), c = 1/2", fits.wave_speed_half);
  print_fit("v_w = sqrt(a + b P_s^c), c = 1/3", fits.wave_speed_third);
  print_fit("P_i = k v_c^m", fits.induced_pressure);
  // The hydrostatic readings of P_i (analysis.hpp), not in the calibration.
  if (fits.hydrostatic_rise.points > 0) {
    print_fit("hydrostatic reading, not in the calibration: (P_i + 2 dH) / 3 = k v_c^m",
              fits.hydrostatic_rise);
  }
  if (fits.hydrostatic_less_confining.points > 0) {
    print_fit("hydrostatic reading, not in the calibration: (P_s + 2 H_s) / 3 - P_c = k v_c^m",
              fits.hydrostatic_less_confining);
  }
  print_fit("U_p = k E*^alpha", fits.peak_energy);
  print_fit("U_p = k M*^beta", fits.peak_momentum);
  std::cout << "T = " << fits.transmission << " +- " << fits.transmission_sd
            << ", lambda = " << fits.decay_length << " +- " << fits.decay_length_sd << " m ("
            << fits.pulses << " pulses)\n";
  scaling::write_calibration(options.output, ex::to_calibration(fits, options.calibration));
  std::cout << "wrote " << options.output << "\n";
}

void setup_calibrate(CLI::App& parent) {
  auto options = std::make_shared<CalibrateOptions>();
  CLI::App* command = parent.add_subcommand(
      "calibrate",
      "Fit the paper's laws (v_w three ways, P_i, both U_p laws, T and lambda) to runs and write "
      "a calibration TOML in the data/calibration/ format, pointing at the runs.");
  command->add_option("runs", options->runs, "Run files or folders");
  command->add_option("--summary", options->summary, "Summary CSV (impact dem analyze/sweep)");
  command->add_option("--output", options->output, "Calibration TOML to write")->required();
  command->add_option("--id", options->calibration.id, "Calibration id")->capture_default_str();
  command->add_option("--description", options->calibration.description, "Description");
  command->add_option("--source", options->calibration.source,
                      "Where the runs are (default: the inputs)");
  command
      ->add_option("--peak-law-pressure", options->calibration.peak_law_pressure,
                   "Confining pressure [Pa] of the pulses the U_p laws are fitted to")
      ->capture_default_str();
  command->callback([options]() { run_calibrate(*options); });
}

// --- sweep -------------------------------------------------------------------

struct SweepCommandOptions {
  std::string file;
  ex::SweepOptions sweep;
  int jobs = 1;
  LammpsSweepCommandOptions lammps;  // --engine lammps, --slurm DIR (dem_lammps_command.cpp)
};

// Starts `jobs` worker processes of this executable on the sweep (claim
// files share the runs out; sweep.hpp) and waits for them all.
// waitpid, retried when a signal interrupts it; false if the child failed.
bool wait_for_worker(pid_t pid) {
  int status = 0;
  pid_t waited = 0;
  do {
    waited = waitpid(pid, &status, 0);
  } while (waited < 0 && errno == EINTR);
  return waited == pid && WIFEXITED(status) && WEXITSTATUS(status) == 0;
}

void run_sweep_workers(const SweepCommandOptions& options) {
  // One OpenMP thread per worker unless asked otherwise: N workers of all
  // the cores each would oversubscribe the machine.
  const int threads = options.sweep.threads > 0 ? options.sweep.threads : 1;
  std::vector<std::string> args{
      "impact", "dem", "sweep", options.file, "--worker", "--threads", std::to_string(threads)};
  if (options.sweep.max_runs > 0) {
    args.push_back("--max-runs");
    args.push_back(std::to_string(options.sweep.max_runs));
  }
  std::vector<char*> argv;
  for (std::string& arg : args) argv.push_back(arg.data());
  argv.push_back(nullptr);
  std::vector<pid_t> workers;
  for (int j = 0; j < options.jobs; ++j) {
    pid_t pid = 0;
    const int error = posix_spawn(&pid, "/proc/self/exe", nullptr, nullptr, argv.data(), environ);
    if (error != 0) {
      // Stop the workers already started rather than leave them running.
      for (const pid_t started : workers) kill(started, SIGTERM);
      for (const pid_t started : workers) wait_for_worker(started);
      throw InputError("cannot start a sweep worker: " + std::string(strerror(error)) +
                       "; rerun to resume");
    }
    workers.push_back(pid);
  }
  int failed = 0;
  for (const pid_t pid : workers) failed += wait_for_worker(pid) ? 0 : 1;
  if (failed > 0) {
    throw InputError(std::to_string(failed) + " of " + std::to_string(options.jobs) +
                     " sweep workers failed (their messages are above); rerun to resume");
  }
}

void run_sweep_command(const SweepCommandOptions& options) {
  if (options.jobs < 1)
    throw InputError("--jobs must be at least 1, got " + describe(options.jobs));
  const ex::Sweep sweep = ex::load_sweep(options.file);
  Provenance provenance = dem_provenance();
  provenance.inputs.emplace_back("sweep", options.file);
  if (run_sweep_elsewhere(options.file, options.sweep, options.lammps, provenance)) return;
  if (options.jobs == 1 || options.sweep.dry_run || options.sweep.worker) {
    const std::size_t done = ex::run_sweep(sweep, options.sweep, provenance, std::cerr);
    if (!options.sweep.worker) std::cout << done << " runs done\n";
    return;
  }
  // The preparation is one chain: done here, before the workers start.
  ex::prepare_sweep_samples(sweep, options.sweep.threads, provenance, std::cerr);
  const std::size_t stale = ex::clear_claims(sweep);
  if (stale > 0) std::cerr << "removed " << stale << " claims left by an interrupted sweep\n";
  run_sweep_workers(options);
  ex::write_sweep_outputs(sweep, provenance, std::cerr);
}

void setup_sweep(CLI::App& parent) {
  auto options = std::make_shared<SweepCommandOptions>();
  CLI::App* command = parent.add_subcommand(
      "sweep",
      "Run every experiment of a sweep file that has no complete run file yet (preparing the "
      "samples first if needed), resumably, then write its summary and calibration.");
  command
      ->add_option("file", options->file, "Sweep TOML file (e.g. data/dem/sanchez2022_sweep.toml)")
      ->required();
  command->add_option("--threads", options->sweep.threads, "OpenMP threads per run (0: default)");
  command
      ->add_option("--jobs", options->jobs,
                   "Runs in parallel, one worker process each (use with --threads 1)")
      ->capture_default_str();
  command->add_flag("--dry-run", options->sweep.dry_run, "List what would run");
  command->add_option("--max-runs", options->sweep.max_runs,
                      "Stop after this many runs (per worker with --jobs)");
  command->add_flag("--worker", options->sweep.worker,
                    "Internal: one of --jobs' processes (claims runs; no summary)");
  add_lammps_sweep_options(*command, options->lammps);
  command->callback([options]() { run_sweep_command(*options); });
}

void setup_dem(CLI::App& app) {
  CLI::App* dem = app.add_subcommand(
      "dem",
      "DEM piston experiments (Sanchez, Scheeres & Quillen 2022) on this project's engine: "
      "prepare, run, analyze, calibrate, sweep.");
  dem->require_subcommand(1);
  setup_prepare(*dem);
  setup_run(*dem);
  setup_analyze(*dem);
  setup_calibrate(*dem);
  setup_sweep(*dem);
  setup_dem_lammps(*dem);
}

}  // namespace

const CommandRegistration kRegistration{"dem", 60, &setup_dem};

}  // namespace impact::app
