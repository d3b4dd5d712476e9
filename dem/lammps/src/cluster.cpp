#include "impact/dem/lammps/cluster.hpp"

#include <filesystem>
#include <fstream>
#include <ostream>

#include "impact/dem/experiments/preparation.hpp"
#include "impact/support/error.hpp"

namespace impact::dem::lammps {

namespace ex = impact::dem::experiments;

namespace {

std::string work_dir(const ex::Sweep& sweep, const ex::SweepRun& run) {
  return (std::filesystem::path(sweep.runs_dir) / "lammps" / run.spec.id).string();
}

// Single-quoted for a POSIX shell.
std::string quoted(const std::string& s) {
  std::string out = "'";
  for (const char c : s) {
    if (c == '\'') {
      out += "'\\''";
    } else {
      out += c;
    }
  }
  return out + "'";
}

}  // namespace

std::size_t run_sweep_on_lammps(const ex::Sweep& sweep, const ex::SweepOptions& options,
                                const LammpsSweepOptions& lammps, const Provenance& provenance,
                                std::ostream& log) {
  std::size_t pending = 0;
  for (const ex::SweepRun& run : sweep.runs) {
    if (!ex::is_complete_run(ex::run_path(sweep, run))) ++pending;
  }
  log << sweep.id << ": " << sweep.runs.size() << " runs, " << pending << " to do on LAMMPS ("
      << lammps.runner.lmp << ", " << lammps.runner.mpi_ranks << " rank(s))\n";
  if (options.dry_run) {
    for (const ex::SweepRun& run : sweep.runs) {
      if (!ex::is_complete_run(ex::run_path(sweep, run))) {
        log << "  " << run.spec.id << " -> " << ex::run_path(sweep, run) << " (work "
            << work_dir(sweep, run) << ")\n";
      }
    }
    return 0;
  }
  ex::prepare_sweep_samples(sweep, options.threads, provenance, log);
  std::size_t done = 0;
  for (const ex::SweepRun& run : sweep.runs) {
    const std::string output = ex::run_path(sweep, run);
    if (ex::is_complete_run(output)) continue;
    if (options.max_runs > 0 && done >= options.max_runs) break;
    ExportSpec spec;
    spec.experiment = run.spec;
    spec.radius_types = lammps.radius_types;
    Provenance p = provenance;
    p.inputs.emplace_back("sample", ex::sample_path(sweep.samples_dir, run.pressure));
    log << "[" << done + 1 << "/" << pending << "] " << run.spec.id << " on LAMMPS ... "
        << std::flush;
    const LammpsRun result =
        run_experiment_on_lammps(ex::sample_path(sweep.samples_dir, run.pressure), spec,
                                 work_dir(sweep, run), output, lammps.runner, p);
    log << result.imported.timing.loop_seconds << " s ("
        << result.imported.timing.ns_per_particle_step << " ns per particle-step)\n";
    ++done;
  }
  if (options.write_outputs) ex::write_sweep_outputs(sweep, provenance, log);
  return done;
}

std::size_t write_slurm_sweep(const ex::Sweep& sweep, const std::string& directory,
                              const SlurmOptions& options, const Provenance& provenance,
                              std::ostream& log) {
  require(options.ranks_per_run >= 1, "ranks per run must be at least 1");
  namespace fs = std::filesystem;
  for (const ex::SweepRun& run : sweep.runs) {
    const std::string sample = ex::sample_path(sweep.samples_dir, run.pressure);
    require(fs::is_regular_file(sample), sample +
                                             " is missing: prepare the samples first (impact "
                                             "dem prepare " +
                                             sweep.file + " --output-dir " + sweep.samples_dir +
                                             ")");
  }
  fs::create_directories(directory);
  const fs::path dir = fs::absolute(directory);
  std::vector<std::pair<std::string, std::string>> jobs;  // folder, run file
  for (const ex::SweepRun& run : sweep.runs) {
    const std::string output = ex::run_path(sweep, run);
    if (ex::is_complete_run(output)) continue;
    ExportSpec spec;
    spec.experiment = run.spec;
    spec.radius_types = options.radius_types;
    const fs::path run_dir = dir / run.spec.id;
    export_lammps(ex::sample_path(sweep.samples_dir, run.pressure), spec, run_dir.string(),
                  provenance);
    jobs.emplace_back(run_dir.string(), fs::absolute(output).string());
  }
  {
    std::ofstream list(dir / "runs.txt");
    for (const auto& job : jobs) list << job.first << "\n";
    require(list.good(), "failed writing " + (dir / "runs.txt").string());
  }
  {
    std::ofstream job(dir / "job.sbatch");
    job << "#!/bin/bash\n"
        << "# " << sweep.id << ": one LAMMPS run per array task, written by "
        << provenance_banner(provenance) << "\n"
        << "# command: " << provenance.command_line << "\n"
        << "# Submit: sbatch " << (dir / "job.sbatch").string() << "\n"
        << "# Then:   bash " << (dir / "import.sh").string() << "\n"
        << "#SBATCH --job-name=impact-" << sweep.id << "\n";
    if (!jobs.empty()) job << "#SBATCH --array=0-" << jobs.size() - 1 << "\n";
    job << "#SBATCH --ntasks=" << options.ranks_per_run << "\n"
        << "#SBATCH --cpus-per-task=1\n"
        << "#SBATCH --time=" << options.time_limit << "\n"
        << "#SBATCH --output=" << (dir / "slurm-%A_%a.out").string() << "\n";
    if (!options.partition.empty()) job << "#SBATCH --partition=" << options.partition << "\n";
    job << "set -euo pipefail\n"
        << "export OMP_NUM_THREADS=1\n"
        << "run_dir=$(sed -n \"$((SLURM_ARRAY_TASK_ID + 1))p\" "
        << quoted((dir / "runs.txt").string()) << ")\n"
        << "cd \"$run_dir\"\n"
        << "srun lmp -in in.lmp -log log.lammps -screen none -nocite\n";
    require(job.good(), "failed writing job.sbatch");
  }
  {
    std::ofstream imp(dir / "import.sh");
    imp << "#!/bin/bash\n"
        << "# After the job array of job.sbatch: every LAMMPS run into the sweep's run files,\n"
        << "# then the summary and the calibration. Written by " << provenance_banner(provenance)
        << "\n"
        << "set -euo pipefail\n"
        << "cd " << quoted(fs::current_path().string()) << "\n";
    for (const auto& job : jobs) {
      imp << quoted(options.impact) << " dem import-lammps " << quoted(job.first) << " --output "
          << quoted(job.second) << "\n";
    }
    imp << quoted(options.impact) << " dem analyze " << quoted(sweep.runs_dir) << " --summary "
        << quoted(sweep.summary_path) << "\n"
        << quoted(options.impact) << " dem calibrate --summary " << quoted(sweep.summary_path)
        << " --output " << quoted(sweep.calibration_path) << "\n";
    require(imp.good(), "failed writing import.sh");
  }
  fs::permissions(dir / "import.sh", fs::perms::owner_exec | fs::perms::group_exec,
                  fs::perm_options::add);
  log << "wrote " << jobs.size() << " LAMMPS runs, " << (dir / "job.sbatch").string()
      << " (sbatch it) and " << (dir / "import.sh").string() << " (run it after the jobs)\n";
  return jobs.size();
}

}  // namespace impact::dem::lammps
