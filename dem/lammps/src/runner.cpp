#include "impact/dem/lammps/runner.hpp"

#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <vector>

#include "impact/support/error.hpp"

extern char** environ;

namespace impact::dem::lammps {

namespace {

std::string error_line(const std::string& log_path) {
  std::ifstream in(log_path);
  std::string line, found;
  while (std::getline(in, line)) {
    if (line.rfind("ERROR", 0) == 0) found = line;
  }
  return found.empty() ? "no ERROR line in " + log_path : found;
}

}  // namespace

LammpsTiming run_lmp(const std::string& directory, const RunnerOptions& options) {
  require(options.mpi_ranks >= 1, "MPI ranks must be at least 1");
  const std::filesystem::path dir = std::filesystem::absolute(directory);
  require(std::filesystem::is_regular_file(dir / ExportFiles::kInput),
          (dir / ExportFiles::kInput).string() + " is missing (run export-lammps first)");
  std::vector<std::string> args;
  if (options.mpi_ranks > 1) {
    args = {options.mpirun};
    if (::geteuid() == 0) args.push_back("--allow-run-as-root");
    args.insert(args.end(), {"-np", std::to_string(options.mpi_ranks)});
  }
  args.insert(args.end(), {options.lmp, "-in", ExportFiles::kInput, "-log", ExportFiles::kLog,
                           "-screen", "none", "-nocite"});
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);

  // One OpenMP thread per rank unless the caller says otherwise.
  std::vector<std::string> env_strings;
  bool has_omp = false;
  for (char** e = environ; *e != nullptr; ++e) {
    env_strings.emplace_back(*e);
    if (env_strings.back().rfind("OMP_NUM_THREADS=", 0) == 0) has_omp = true;
  }
  if (!has_omp) env_strings.emplace_back("OMP_NUM_THREADS=1");
  std::vector<char*> envp;
  for (std::string& e : env_strings) envp.push_back(e.data());
  envp.push_back(nullptr);

  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addchdir_np(&actions, dir.c_str());
  pid_t pid = 0;
  const int rc = ::posix_spawnp(&pid, argv[0], &actions, nullptr, argv.data(), envp.data());
  posix_spawn_file_actions_destroy(&actions);
  require(rc == 0, "cannot start '" + args[0] + "': " + std::strerror(rc) +
                       " (install the Debian package lammps, or pass --lmp PATH)");
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR)
      throw NumericalError("waiting for LAMMPS failed: " + std::string(std::strerror(errno)));
  }
  const std::string log = (dir / ExportFiles::kLog).string();
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    throw NumericalError("LAMMPS failed in " + dir.string() + " (" +
                         (WIFEXITED(status) ? "exit status " + std::to_string(WEXITSTATUS(status))
                                            : std::string("killed by a signal")) +
                         "): " + error_line(log));
  }
  return read_lammps_timing(log);
}

LammpsRun run_experiment_on_lammps(const std::string& sample, const ExportSpec& spec,
                                   const std::string& work_dir, const std::string& output,
                                   const RunnerOptions& options, const Provenance& provenance) {
  LammpsRun run;
  run.exported = export_lammps(sample, spec, work_dir, provenance);
  run_lmp(work_dir, options);
  run.imported = import_lammps_run(work_dir, output, provenance);
  return run;
}

}  // namespace impact::dem::lammps
