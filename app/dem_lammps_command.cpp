// `impact dem export-lammps` / `impact dem import-lammps`: an experiment of
// the project handed to LAMMPS and its output read back as a run file
// (dem/lammps/, docs/lammps.md); and the LAMMPS options of `impact dem sweep`.
#include <filesystem>
#include <iostream>
#include <memory>

#include "commands.hpp"
#include "dem_lammps.hpp"
#include "dem_options.hpp"
#include "impact/dem/experiments/summary.hpp"
#include "impact/dem/lammps/cluster.hpp"
#include "impact/dem/lammps/compare.hpp"
#include "impact/dem/lammps/runner.hpp"
#include "impact/support/error.hpp"

namespace impact::app {

namespace {

namespace ex = impact::dem::experiments;
namespace lm = impact::dem::lammps;

void print_timing(const lm::LammpsTiming& t) {
  std::cout << "LAMMPS: " << t.loop_seconds << " s for " << t.steps << " steps of " << t.atoms - 1
            << " spheres on " << t.procs << " rank(s): " << t.ns_per_particle_step
            << " ns per particle-step\n";
}

// --- export-lammps -----------------------------------------------------------

struct ExportOptions {
  std::string sample, output_dir, kind = "compression", tile = "1,1", output;
  lm::ExportSpec spec;
  lm::RunnerOptions runner;
  bool run = false;
};

void run_export(ExportOptions options) {
  options.spec.experiment.kind = ex::parse_kind(options.kind);
  lm::parse_tile(options.tile, options.spec.tile_x, options.spec.tile_z);
  require(options.output.empty() || options.run,
          "--output needs --run (import-lammps imports a "
          "folder LAMMPS has run in)");
  if (options.spec.experiment.id.empty()) {
    options.spec.experiment.id = std::filesystem::path(options.output_dir).filename().string();
  }
  Provenance provenance = dem_provenance();
  provenance.inputs.emplace_back("sample", options.sample);
  const lm::ExportResult r =
      lm::export_lammps(options.sample, options.spec, options.output_dir, provenance);
  std::cout << "wrote " << options.output_dir << "/{" << lm::ExportFiles::kData << ", "
            << lm::ExportFiles::kInput << ", " << lm::ExportFiles::kMetadata << "}: " << r.spheres
            << " spheres, " << r.steps << " steps of " << r.parameters.time_step << " s, "
            << r.grid.count << " slices\n"
            << "contact law: " << r.types.count() << " radius classes, " << r.law.walls.size()
            << " wall fixes per wall, damping within +-" << 100.0 * r.law.pair_max_error
            << "% (pairs), +-" << 100.0 * r.law.wall_max_error
            << "% (walls) of the project's (e(v_ref) in [" << r.law.restitution_low << ", "
            << r.law.restitution_high << "]; one class: +-" << 100.0 * r.law.single_class_error
            << "%, [" << r.law.single_class_restitution_low << ", "
            << r.law.single_class_restitution_high << "])\n";
  if (!options.spec.engine_sample.empty()) {
    std::cout << "wrote " << options.spec.engine_sample
              << " (the same start for the project's engine: impact dem run --sample ...)\n";
  }
  if (!options.run) {
    std::cout << "run it: cd " << options.output_dir << " && lmp -in " << lm::ExportFiles::kInput
              << "; then impact dem import-lammps " << options.output_dir << " --output RUN.h5\n";
    return;
  }
  print_timing(lm::run_lmp(options.output_dir, options.runner));
  if (!options.output.empty()) {
    const lm::ImportResult imported =
        lm::import_lammps_run(options.output_dir, options.output, dem_provenance());
    print_run(imported.record, options.output);
  }
}

void add_runner_options(CLI::App& command, lm::RunnerOptions& runner) {
  command.add_option("--lmp", runner.lmp, "LAMMPS executable")->capture_default_str();
  command.add_option("--mpi-ranks", runner.mpi_ranks, "MPI ranks (mpirun -np N) per LAMMPS run")
      ->capture_default_str();
}

void setup_export(CLI::App& parent) {
  auto options = std::make_shared<ExportOptions>();
  CLI::App* command = parent.add_subcommand(
      "export-lammps",
      "Write a LAMMPS data file and input script (and run.json) that run one experiment of the "
      "project from a settled sample: the contact law mapped onto pair_style granular, the "
      "walls, the piston and the per-slice diagnostics (docs/lammps.md).");
  ex::ExperimentSpec& s = options->spec.experiment;
  command->add_option("--sample", options->sample, "Sample checkpoint (impact dem prepare)")
      ->required();
  command->add_option("--output-dir", options->output_dir, "Folder for the LAMMPS files")
      ->required();
  command->add_option("--kind", options->kind, "compression or pulse")->capture_default_str();
  add_experiment_options(*command, s);
  command->add_option("--id", s.id, "Run id (default: the folder's name)");
  command->add_option("--tile", options->tile, "Copies of the periodic sample along x,z: NX,NZ")
      ->capture_default_str();
  command
      ->add_option("--radius-types", options->spec.radius_types,
                   "Radius classes (atom types) for the damping constants")
      ->capture_default_str();
  command
      ->add_option("--wall-classes", options->spec.wall_classes,
                   "Wall fixes per wall, each for consecutive radius classes (0: one per class; "
                   "fewer run faster, with a wider bound on the walls' damping)")
      ->capture_default_str();
  command->add_option("--engine-sample", options->spec.engine_sample,
                      "Also write the state LAMMPS starts from (tiled, springs unloaded) as a "
                      "checkpoint for impact dem run");
  command->add_flag("--run", options->run, "Run LAMMPS in the folder afterwards");
  command->add_option("--output", options->output,
                      "With --run: import the result into this run file (.h5)");
  add_runner_options(*command, options->runner);
  command->callback([options]() { run_export(*options); });
}

// --- import-lammps -----------------------------------------------------------

struct ImportOptions {
  std::string directory, output;
};

void run_import(const ImportOptions& options) {
  Provenance provenance = dem_provenance();
  const lm::ImportResult r = lm::import_lammps_run(options.directory, options.output, provenance);
  print_run(r.record, options.output);
  if (r.record.complete) print_timing(r.timing);
}

void setup_import(CLI::App& parent) {
  auto options = std::make_shared<ImportOptions>();
  CLI::App* command = parent.add_subcommand(
      "import-lammps",
      "Read the output of a LAMMPS run of export-lammps back into the project's HDF5 run file "
      "(for impact dem analyze / calibrate), with its parameters and provenance.");
  command->add_option("directory", options->directory, "The export folder LAMMPS ran in")
      ->required();
  command->add_option("--output", options->output, "Run file to write (.h5)")->required();
  command->callback([options]() { run_import(*options); });
}

// --- compare-runs ------------------------------------------------------------

struct CompareOptions {
  std::string a, b, name_a = "engine", name_b = "lammps", csv;
  std::size_t profiles = 4;
};

void run_compare(const CompareOptions& options) {
  const ex::RunRecord a = ex::read_run(options.a);
  const ex::RunRecord b = ex::read_run(options.b);
  const lm::RunComparison c = lm::compare_runs(a, options.a, b, options.b);
  const std::string& na = options.name_a;
  const std::string& nb = options.name_b;
  if (c.a.kind == "compression") {
    std::cout << "v_w " << na << " = " << c.a.wave_speed << " +- " << c.a.wave_speed_sd << " m/s, "
              << nb << " = " << c.b.wave_speed << " +- " << c.b.wave_speed_sd << " m/s, difference "
              << 100.0 * c.wave_speed_difference << "%\n"
              << "P_s " << na << " = " << c.a.stable_pressure << " Pa, " << nb << " = "
              << c.b.stable_pressure << " Pa, difference " << 100.0 * c.stable_pressure_difference
              << "%\n";
  } else {
    std::cout << "U_p " << na << " = " << c.a.peak_speed << " m/s (arrived " << c.a.peak_arrived
              << "), " << nb << " = " << c.b.peak_speed << " m/s (arrived " << c.b.peak_arrived
              << "), difference " << 100.0 * c.peak_speed_difference << "%\n"
              << "energy lost / impactor's: " << na << " " << c.a.loss_vs_impactor << ", " << nb
              << " " << c.b.loss_vs_impactor << ", difference " << 100.0 * c.loss_difference
              << "%\n";
  }
  if (!options.csv.empty()) {
    lm::write_profile_csv(options.csv, a, na, b, nb, options.profiles, dem_provenance());
    std::cout << "wrote " << options.csv << "\n";
  }
}

void setup_compare(CLI::App& parent) {
  auto options = std::make_shared<CompareOptions>();
  CLI::App* command = parent.add_subcommand(
      "compare-runs",
      "Two run files of the same experiment (e.g. the engine's and LAMMPS'): v_w and P_s, or U_p "
      "and the energy lost, side by side, and their per-slice P_yy profiles as CSV.");
  command->add_option("a", options->a, "First run file")->required();
  command->add_option("b", options->b, "Second run file")->required();
  command->add_option("--name-a", options->name_a, "Name of the first run")->capture_default_str();
  command->add_option("--name-b", options->name_b, "Name of the second run")->capture_default_str();
  command->add_option("--csv", options->csv, "Write the P_yy profiles of both to this CSV");
  command->add_option("--profiles", options->profiles, "Profiles (sample times) in the CSV")
      ->capture_default_str();
  command->callback([options]() { run_compare(*options); });
}

}  // namespace

void setup_dem_lammps(CLI::App& dem) {
  setup_export(dem);
  setup_import(dem);
  setup_compare(dem);
}

void add_lammps_sweep_options(CLI::App& sweep, LammpsSweepCommandOptions& options) {
  sweep
      .add_option("--engine", options.engine,
                  "project or lammps (export -> lmp -> import; one run at a time, --jobs does not "
                  "apply, use --mpi-ranks)")
      ->capture_default_str()
      ->check(CLI::IsMember({"project", "lammps"}));
  sweep.add_option("--slurm", options.slurm,
                   "Write one LAMMPS input per run and a Slurm job array into this folder "
                   "instead of running");
  sweep.add_option("--lmp", options.lmp, "LAMMPS executable (--engine lammps)")
      ->capture_default_str();
  sweep.add_option("--mpi-ranks", options.mpi_ranks, "MPI ranks per LAMMPS run")
      ->capture_default_str();
  sweep.add_option("--slurm-time", options.time_limit, "Slurm time limit per run")
      ->capture_default_str();
  sweep.add_option("--slurm-partition", options.partition, "Slurm partition");
}

bool run_sweep_elsewhere(const std::string& file, const ex::SweepOptions& sweep_options,
                         const LammpsSweepCommandOptions& options, const Provenance& provenance) {
  if (options.engine != "lammps" && options.slurm.empty()) return false;
  const ex::Sweep sweep = ex::load_sweep(file);
  if (!options.slurm.empty()) {
    lm::SlurmOptions slurm;
    slurm.ranks_per_run = options.mpi_ranks;
    slurm.time_limit = options.time_limit;
    slurm.partition = options.partition;
    slurm.impact = std::filesystem::canonical("/proc/self/exe").string();
    lm::write_slurm_sweep(sweep, options.slurm, slurm, provenance, std::cout);
    return true;
  }
  lm::LammpsSweepOptions lammps;
  lammps.runner.lmp = options.lmp;
  lammps.runner.mpi_ranks = options.mpi_ranks;
  const std::size_t done =
      lm::run_sweep_on_lammps(sweep, sweep_options, lammps, provenance, std::cerr);
  std::cout << done << " runs done on LAMMPS\n";
  return true;
}

}  // namespace impact::app
