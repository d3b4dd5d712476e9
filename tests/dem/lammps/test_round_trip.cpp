// Export -> LAMMPS -> import on a reduced column, against the project's
// engine on the same start.
//
// The reduced column of tests/dem/reduced_column.hpp: 400 spheres of
// 2-3 cm, 15 x 15 cm, about 0.26 m high, grains 1000 times softer than
// basalt (Y = 7.8e7 Pa, so dt = 1e-5 s), settled at 1 kPa. export_lammps
// writes it for LAMMPS and, with the same tiled-and-springless state, a
// checkpoint for the engine (export.hpp: a data file cannot carry the
// tangential springs); `lmp` (found by CMake, an external process) runs the
// compression and the pulse, import_lammps_run reads them back into run
// files, and the engine runs the same experiments from its checkpoint.
//
// What is checked, and why these tolerances:
// - the first sample (t = 0, before any step) is the same state in both
//   frames: sphere counts per slice equal, kinetic energies per slice within
//   1e-9 relative (positions, velocities, spins and masses went through the
//   rotation and %.17g text), and LAMMPS' whole-container P_yy (pair virial
//   plus wall contacts, converted to the project's sign and volume) within
//   5% of the 1 kPa on the piston, the virial-theorem check the engine's
//   own end-to-end test makes;
// - the prescribed piston is at the same height at the end (1e-9 m:
//   constant velocity in both);
// - the compression front speed v_w of LAMMPS within 10% of the engine's
//   (the target for CI). The elastic law, the friction law and the
//   integrator are the same; the dashpot differs per contact by at most the
//   class bound (about +-6% in damping, +-0.02 in restitution), and the
//   tangential contact velocity by xi/2r; on the paper-size column the two
//   agree within 0.1% (docs/lammps.md), so 10% only allows for the 5 cm
//   slices' coarse front on a 0.26 m column;
// - the pulse: both runs see the peak arrive, and the energy lost against
//   the impactor's agrees within 10% (same reasoning: only the damping
//   constants differ, within their bound).
// - sweeps: `sweep --slurm` and `sweep --engine lammps` on a two-run sweep
//   file (exact checks on what is written).
// All in one test so that the sample is prepared once (gtest_discover_tests
// runs each test in its own process): about 2 s of LAMMPS and under 10 s in
// all in Release, about 30 s under AddressSanitizer (the preparation).
#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

#include "dem/reduced_column.hpp"
#include "impact/dem/experiments/experiment.hpp"
#include "impact/dem/experiments/preparation.hpp"
#include "impact/dem/experiments/summary.hpp"
#include "impact/dem/experiments/sweep.hpp"
#include "impact/dem/lammps/cluster.hpp"
#include "impact/dem/lammps/runner.hpp"

#ifndef IMPACT_LMP
#error "IMPACT_LMP (the lmp executable) must be defined"
#endif

namespace impact::dem::lammps {
namespace {

namespace ex = impact::dem::experiments;

constexpr double kPressure = 1000.0;

class LammpsRoundTrip : public ::testing::Test {
 public:
  static void SetUpTestSuite() {
    dir_ = new std::string((std::filesystem::temp_directory_path() /
                            ("impact_dem_lammps_" + std::to_string(::getpid())))
                               .string());
    std::filesystem::remove_all(*dir_);
    ex::prepare_samples(dem::testing::reduced_column({kPressure}), *dir_, build_provenance());
  }
  static void TearDownTestSuite() {
    std::filesystem::remove_all(*dir_);
    delete dir_;
  }

  struct Pair {
    ex::RunRecord lammps, engine;
    ex::RunSummary lammps_row, engine_row;
  };

  static Pair run_both(const std::string& id, ex::ExperimentKind kind, double speed,
                       double duration) {
    ExportSpec spec;
    spec.experiment.id = id;
    spec.experiment.kind = kind;
    spec.experiment.piston_speed = speed;
    spec.experiment.duration = duration;
    spec.experiment.time_step = 1e-5;
    spec.experiment.threads = 1;
    spec.engine_sample = *dir_ + "/" + id + "_engine_sample.h5";
    RunnerOptions runner;
    runner.lmp = IMPACT_LMP;
    const std::string lammps_file = *dir_ + "/" + id + "_lammps.h5";
    run_experiment_on_lammps(ex::sample_path(*dir_, kPressure), spec, *dir_ + "/" + id, lammps_file,
                             runner, build_provenance());
    const std::string engine_file = *dir_ + "/" + id + "_engine.h5";
    ex::run_experiment(spec.engine_sample, spec.experiment, engine_file, build_provenance());
    Pair p;
    p.lammps = ex::read_run(lammps_file);
    p.engine = ex::read_run(engine_file);
    p.lammps_row = ex::summarise_run(p.lammps, lammps_file);
    p.engine_row = ex::summarise_run(p.engine, engine_file);
    return p;
  }

  static std::string* dir_;
};

std::string* LammpsRoundTrip::dir_ = nullptr;

void check_compression(const LammpsRoundTrip::Pair& p, const std::string& dir) {
  ASSERT_TRUE(p.lammps.complete);
  ASSERT_TRUE(ex::is_complete_run(dir + "/compression_lammps.h5"));
  ASSERT_EQ(p.lammps.samples.size(), p.engine.samples.size());
  ASSERT_EQ(p.lammps.grid.count, p.engine.grid.count);
  EXPECT_EQ(p.lammps.parameters.kind, "compression");
  EXPECT_DOUBLE_EQ(p.lammps.parameters.initial_height, p.engine.parameters.initial_height);

  const ex::Sample& l0 = p.lammps.samples.front();
  const ex::Sample& e0 = p.engine.samples.front();
  EXPECT_DOUBLE_EQ(l0.time, e0.time);
  for (std::size_t k = 0; k < p.lammps.grid.count; ++k) {
    EXPECT_EQ(l0.sphere_count[k], e0.sphere_count[k]) << "slice " << k;
    EXPECT_NEAR(l0.kinetic_translational[k], e0.kinetic_translational[k],
                1e-9 * e0.kinetic_translational[k])
        << "slice " << k;
    EXPECT_NEAR(l0.kinetic_rotational[k], e0.kinetic_rotational[k],
                1e-9 * e0.kinetic_rotational[k] + 1e-30)
        << "slice " << k;
  }
  EXPECT_NEAR(l0.container_stress(1, 1) / kPressure, 1.0, 0.05);
  EXPECT_NEAR(l0.piston_pressure / kPressure, 1.0, 0.01);
  EXPECT_NEAR(p.lammps.samples.back().piston_y, p.engine.samples.back().piston_y, 1e-9);

  std::cout << "v_w: engine " << p.engine_row.wave_speed << " m/s, LAMMPS "
            << p.lammps_row.wave_speed << " m/s\n";
  ASSERT_TRUE(std::isfinite(p.engine_row.wave_speed));
  ASSERT_TRUE(std::isfinite(p.lammps_row.wave_speed));
  EXPECT_NEAR(p.lammps_row.wave_speed / p.engine_row.wave_speed, 1.0, 0.10)
      << "LAMMPS " << p.lammps_row.wave_speed << " m/s, engine " << p.engine_row.wave_speed
      << " m/s";
  EXPECT_GT(p.lammps_row.stable_pressure, kPressure);
}

void check_pulse(const LammpsRoundTrip::Pair& p) {
  ASSERT_TRUE(p.lammps.complete);
  EXPECT_EQ(p.lammps.parameters.kind, "pulse");
  std::cout << "pulse: U_p engine " << p.engine_row.peak_speed << " m/s, LAMMPS "
            << p.lammps_row.peak_speed << " m/s; energy lost engine "
            << p.engine_row.loss_vs_impactor << ", LAMMPS " << p.lammps_row.loss_vs_impactor
            << "\n";
  ASSERT_TRUE(p.engine_row.peak_arrived);
  ASSERT_TRUE(p.lammps_row.peak_arrived);
  EXPECT_NEAR(p.lammps_row.loss_vs_impactor / p.engine_row.loss_vs_impactor, 1.0, 0.10)
      << "LAMMPS " << p.lammps_row.loss_vs_impactor << ", engine " << p.engine_row.loss_vs_impactor;
  // The free piston starts at the kick speed in both.
  EXPECT_NEAR(p.lammps.samples.front().piston_velocity, -0.5, 1e-12);
}

// A sweep file of two runs on the reduced sample: `sweep --engine lammps`
// writes the run files the engine's sweep would (complete, at run_path), and
// `sweep --slurm` writes one export per run not yet done, runs.txt and a job
// array of that many tasks, and an import script naming every run file.
void check_sweeps(const std::string& dir) {
  const std::string root = dir + "/sweep";
  std::filesystem::create_directories(root);
  const std::string file = root + "/sweep.toml";
  {
    std::ofstream toml(file);
    toml << "[sweep]\nid = \"lammps-test\"\ndescription = \"two runs\"\n"
         << "samples_dir = \"" << dir << "\"\nruns_dir = \"" << root << "/runs\"\n"
         << "summary = \"" << root << "/summary.csv\"\ncalibration = \"" << root
         << "/calibration.toml\"\n\n[preparation]\npressures_pa = [1000]\n\n"
         << "[run]\ntime_step_s = 1e-5\nrestitution = 0.5\nsample_interval_s = 5e-4\n"
         << "slice_thickness_m = 0.05\n\n"
         << "[[experiment]]\nkind = \"compression\"\npressures_pa = [1000]\n"
         << "speeds_m_s = [0.1, 0.2]\nduration_s = 0.004\n";
  }
  const ex::Sweep sweep = ex::load_sweep(file);
  ASSERT_EQ(sweep.runs.size(), 2u);

  // Slurm first, while no run is complete: two jobs.
  SlurmOptions slurm;
  slurm.ranks_per_run = 4;
  std::ostringstream log;
  EXPECT_EQ(write_slurm_sweep(sweep, root + "/slurm", slurm, build_provenance(), log), 2u);
  for (const ex::SweepRun& run : sweep.runs) {
    EXPECT_TRUE(std::filesystem::is_regular_file(root + "/slurm/" + run.spec.id + "/in.lmp"));
    EXPECT_TRUE(std::filesystem::is_regular_file(root + "/slurm/" + run.spec.id + "/data.lmp"));
  }
  std::ifstream job(root + "/slurm/job.sbatch");
  const std::string text((std::istreambuf_iterator<char>(job)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("#SBATCH --array=0-1\n"), std::string::npos);
  EXPECT_NE(text.find("#SBATCH --ntasks=4\n"), std::string::npos);
  EXPECT_NE(text.find("srun lmp -in in.lmp"), std::string::npos);
  std::ifstream import(root + "/slurm/import.sh");
  const std::string script((std::istreambuf_iterator<char>(import)),
                           std::istreambuf_iterator<char>());
  for (const ex::SweepRun& run : sweep.runs) {
    EXPECT_NE(script.find(std::filesystem::absolute(ex::run_path(sweep, run)).string()),
              std::string::npos)
        << run.spec.id;
  }

  // Then LAMMPS here: the run files appear, complete, where the engine puts them.
  LammpsSweepOptions lammps;
  lammps.runner.lmp = IMPACT_LMP;
  ex::SweepOptions options;
  options.write_outputs = false;  // two runs do not make a calibration
  EXPECT_EQ(run_sweep_on_lammps(sweep, options, lammps, build_provenance(), log), 2u);
  for (const ex::SweepRun& run : sweep.runs) {
    EXPECT_TRUE(ex::is_complete_run(ex::run_path(sweep, run))) << run.spec.id;
  }
  // Nothing left to do, and nothing left for Slurm.
  EXPECT_EQ(run_sweep_on_lammps(sweep, options, lammps, build_provenance(), log), 0u);
  EXPECT_EQ(write_slurm_sweep(sweep, root + "/slurm2", slurm, build_provenance(), log), 0u);
}

// One test, one process: the sample is prepared once (most of the time under
// AddressSanitizer) for the three checks.
TEST_F(LammpsRoundTrip, CompressionPulseAndSweepsMatchTheEngine) {
  {
    SCOPED_TRACE("compression");
    check_compression(run_both("compression", ex::ExperimentKind::kCompression, 0.1, 0.012), *dir_);
  }
  {
    SCOPED_TRACE("pulse");
    check_pulse(run_both("pulse", ex::ExperimentKind::kPulse, 0.5, 0.03));
  }
  {
    SCOPED_TRACE("sweeps");
    check_sweeps(*dir_);
  }
}

}  // namespace
}  // namespace impact::dem::lammps
