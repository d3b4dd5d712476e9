// The whole pipeline on a reduced column: prepare, compress, pulse,
// analyze, calibrate.
//
// The column is tests/dem/reduced_column.hpp's (400 spheres, about 0.26 m
// high, grains 1000 times softer than basalt, dt = 1e-5 s), settled at 1 and
// 5 kPa. The checks are physical, not the paper's numbers: a front speed
// that is positive, finite and larger at the higher confining pressure and
// at the higher piston speed, energy lost between 0 and 1, the bottom-wall
// and piston pressures equal to the applied one within 1% (statics; the
// paper's deviations are 0.001%-1%), the whole-container P_yy equal to it
// too (virial theorem, 5%), and a calibration file that load_calibration
// accepts.
#include <gtest/gtest.h>

#include <unistd.h>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "dem/reduced_column.hpp"
#include "impact/dem/checkpoint.hpp"
#include "impact/dem/experiments/calibration_writer.hpp"
#include "impact/dem/experiments/experiment.hpp"
#include "impact/dem/experiments/preparation.hpp"
#include "impact/dem/experiments/summary.hpp"
#include "impact/dem/experiments/sweep.hpp"
#include "impact/scaling/calibration.hpp"

namespace impact::dem::experiments {
namespace {

constexpr double kLow = 1000.0, kHigh = 5000.0;

class ReducedColumn : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new std::string(
        (std::filesystem::temp_directory_path() / ("impact_dem_e2e_" + std::to_string(::getpid())))
            .string());
    std::filesystem::remove_all(*dir_);
    const PreparationSpec spec = testing::reduced_column({kLow, kHigh});
    samples_ = new std::vector<PreparedSample>(prepare_samples(spec, *dir_, build_provenance()));
    spec_ = new PreparationSpec(spec);
  }
  static void TearDownTestSuite() {
    std::filesystem::remove_all(*dir_);
    delete dir_;
    delete samples_;
    delete spec_;
  }

 public:
  static RunSummary run_in(const std::string& dir, const std::string& id, ExperimentKind kind,
                           double pressure, double speed, double duration, double thickness) {
    ExperimentSpec spec;
    spec.id = id;
    spec.kind = kind;
    spec.piston_speed = speed;
    spec.piston_thickness = thickness;
    spec.duration = duration;
    spec.time_step = 1e-5;
    spec.threads = 1;
    const std::string out = dir + "/" + id + ".h5";
    run_experiment(sample_path(dir, pressure), spec, out, build_provenance());
    return summarise_run(read_run(out), id + ".h5");
  }

  static std::string* dir_;
  static std::vector<PreparedSample>* samples_;
  static PreparationSpec* spec_;
};

RunSummary run(const std::string* dir, const std::string& id, ExperimentKind kind, double pressure,
               double speed, double duration, double thickness = 0.0) {
  return ReducedColumn::run_in(*dir, id, kind, pressure, speed, duration, thickness);
}

std::string* ReducedColumn::dir_ = nullptr;
std::vector<PreparedSample>* ReducedColumn::samples_ = nullptr;
PreparationSpec* ReducedColumn::spec_ = nullptr;

void check_prepared_samples(const std::vector<PreparedSample>* samples_, const std::string* dir_) {
  ASSERT_EQ(samples_->size(), 2u);
  for (const PreparedSample& s : *samples_) {
    EXPECT_LT(s.deviation, 0.01) << s.pressure;
    EXPECT_NEAR(s.bottom_pressure / s.pressure, 1.0, 0.01) << s.pressure;
    EXPECT_NEAR(s.piston_pressure / s.pressure, 1.0, 0.01) << s.pressure;
    EXPECT_GT(s.height, 0.2);
    EXPECT_LT(s.height, 0.3);
    EXPECT_GT(s.filling_fraction, 0.5);
    EXPECT_LT(s.filling_fraction, 0.7);
    // Whole-container P_yy of the settled state equals the piston pressure.
    const Simulation sim = load_checkpoint(s.path, 1);
    const Sample m = measure(sim, SliceGrid::covering(sim.piston().y, 0.05, 0.0225));
    EXPECT_NEAR(m.container_stress(1, 1) / s.pressure, 1.0, 0.05) << s.pressure;
  }
  EXPECT_TRUE(std::filesystem::exists(*dir_ + "/samples.csv"));
}

void check_pipeline(const std::string* dir_) {
  std::vector<RunSummary> rows;
  rows.push_back(run(dir_, "c_low_slow", ExperimentKind::kCompression, kLow, 0.005, 0.012));
  rows.push_back(run(dir_, "c_high_slow", ExperimentKind::kCompression, kHigh, 0.005, 0.012));
  rows.push_back(run(dir_, "c_low_fast", ExperimentKind::kCompression, kLow, 0.1, 0.012));
  rows.push_back(run(dir_, "p_low", ExperimentKind::kPulse, kLow, 0.5, 0.03));
  // Twice the mass at three times the speed: 18 times the energy, so that
  // the two peaks arrive samples apart and the U_p laws can be fitted.
  rows.push_back(run(dir_, "p_low_heavy", ExperimentKind::kPulse, kLow, 1.5, 0.03, 0.08));
  for (const RunSummary& r : rows) {
    EXPECT_NEAR(r.start_bottom_pressure / r.confining_pressure, 1.0, 0.01) << r.id;
  }
  for (int c = 0; c < 3; ++c) {
    const RunSummary& r = rows[c];
    EXPECT_TRUE(std::isfinite(r.wave_speed)) << r.id;
    EXPECT_GT(r.wave_speed, 0.0) << r.id;
    EXPECT_LT(r.wave_speed_sd, 0.2 * r.wave_speed) << r.id;
    EXPECT_GT(r.stable_pressure, r.confining_pressure) << r.id;
    // A column compressed from the top with its sides held (periodic) takes
    // a horizontal stress that is a fraction of the vertical one (for
    // granular matter K = dH / P_i ~ 1 - sin(friction angle), Jaky 1944:
    // between 0 and 1).
    EXPECT_GT(r.induced_horizontal_stress, 0.0) << r.id;
    EXPECT_LT(r.induced_horizontal_stress, r.induced_pressure) << r.id;
  }
  EXPECT_GT(rows[1].wave_speed, rows[0].wave_speed);  // higher P_c, faster front
  EXPECT_GT(rows[2].wave_speed, rows[0].wave_speed);  // higher v_c, higher P_s, faster
  EXPECT_GT(rows[2].induced_pressure, rows[0].induced_pressure);
  for (int p = 3; p < 5; ++p) {
    const RunSummary& r = rows[p];
    EXPECT_TRUE(r.peak_arrived) << r.id;
    EXPECT_GT(r.peak_speed, 0.0) << r.id;
    EXPECT_GT(r.loss_vs_grains, 0.0) << r.id;
    EXPECT_LT(r.loss_vs_grains, 1.0) << r.id;
    EXPECT_GT(r.loss_vs_impactor, 0.0) << r.id;
    EXPECT_LT(r.loss_vs_impactor, 1.0) << r.id;
  }
  EXPECT_NEAR(rows[4].impactor_energy_per_area / rows[3].impactor_energy_per_area, 18.0, 1e-9);
  EXPECT_GT(rows[4].peak_speed, rows[3].peak_speed);  // more energy, faster peak

  const std::string csv = *dir_ + "/summary.csv";
  write_summary_csv(csv, rows, build_provenance());
  const std::vector<RunSummary> back = read_summary_csv(csv);
  ASSERT_EQ(back.size(), rows.size());
  EXPECT_NEAR(back[0].wave_speed, rows[0].wave_speed, 1e-8 * rows[0].wave_speed);
  EXPECT_NEAR(back[0].stable_horizontal_stress, rows[0].stable_horizontal_stress,
              1e-8 * rows[0].stable_horizontal_stress);
  EXPECT_NEAR(back[0].induced_horizontal_stress, rows[0].induced_horizontal_stress,
              1e-8 * rows[0].induced_horizontal_stress);

  CalibrationOptions options;
  options.id = "e2e";
  options.source = csv;
  options.peak_law_pressure = kLow;
  const StudyFits fits = fit_study(back, options);
  // The rise of trace / 3 is fitted too, over the three compressions
  // (positive for each, as 0 < dH above).
  EXPECT_EQ(fits.hydrostatic_rise.points, 3u);
  const std::string toml = *dir_ + "/calibration.toml";
  scaling::write_calibration(toml, to_calibration(fits, options));
  const scaling::Calibration loaded = scaling::load_calibration(toml);
  EXPECT_EQ(loaded.source, csv);
  EXPECT_GT(loaded.transmission_rate.value, 0.0);
  EXPECT_LE(loaded.transmission_rate.value, 1.0);
  EXPECT_NEAR(loaded.decay_length_m.value, rows[3].travel_distance, 1e-9);
  EXPECT_EQ(loaded.wave_speed.size(), 3u);
}

// A run interrupted twice and resumed gives bitwise the run done in one go
// (the engine restarts bitwise from its checkpoint).
void check_resume(const std::string* dir_) {
  ExperimentSpec spec;
  spec.id = "resume";
  spec.kind = ExperimentKind::kPulse;
  spec.piston_speed = 0.2;
  spec.duration = 0.004;
  spec.time_step = 1e-5;
  spec.threads = 1;
  const std::string sample = sample_path(*dir_, kLow);
  const RunRecord whole = run_experiment(sample, spec, *dir_ + "/whole.h5", build_provenance());
  spec.pause_after = 30;
  const std::string out = *dir_ + "/pieces.h5";
  RunRecord piece = run_experiment(sample, spec, out, build_provenance());
  EXPECT_FALSE(piece.complete);
  EXPECT_TRUE(std::filesystem::exists(out + ".partial"));
  EXPECT_FALSE(is_complete_run(out));
  while (!piece.complete) piece = run_experiment(sample, spec, out, build_provenance());
  EXPECT_FALSE(std::filesystem::exists(out + ".partial"));
  EXPECT_FALSE(std::filesystem::exists(out + ".state.h5"));
  const RunRecord back = read_run(out);
  ASSERT_EQ(back.samples.size(), whole.samples.size());
  for (std::size_t s = 0; s < back.samples.size(); ++s) {
    ASSERT_EQ(back.samples[s].kinetic_translational, whole.samples[s].kinetic_translational) << s;
    ASSERT_EQ(back.samples[s].piston_y, whole.samples[s].piston_y) << s;
  }
}

// Sweep workers share runs through claim files: a run another worker has
// claimed is left to it, a run that is complete is not redone, and
// clear_claims removes what an interrupted sweep left.
void check_sweep_workers(const std::string* dir_) {
  Sweep sweep;
  sweep.id = "workers";
  sweep.samples_dir = *dir_;
  sweep.runs_dir = *dir_ + "/workers";
  sweep.preparation.pressures = {kLow, kHigh};
  for (const char* id : {"a", "b"}) {
    SweepRun run;
    run.pressure = kLow;
    run.spec.id = id;
    run.spec.kind = ExperimentKind::kCompression;
    run.spec.piston_speed = 0.1;
    run.spec.duration = 0.002;
    run.spec.time_step = 1e-5;
    sweep.runs.push_back(run);
  }
  std::filesystem::create_directories(sweep.runs_dir);
  std::ofstream(run_path(sweep, sweep.runs[0]) + ".claim") << "another worker\n";
  SweepOptions worker;
  worker.worker = true;
  worker.threads = 1;
  std::ostringstream log;
  EXPECT_EQ(run_sweep(sweep, worker, build_provenance(), log), 1u) << log.str();
  EXPECT_FALSE(std::filesystem::exists(run_path(sweep, sweep.runs[0])));
  EXPECT_TRUE(is_complete_run(run_path(sweep, sweep.runs[1])));
  EXPECT_FALSE(std::filesystem::exists(run_path(sweep, sweep.runs[1]) + ".claim"));
  EXPECT_EQ(clear_claims(sweep), 1u);
  EXPECT_EQ(run_sweep(sweep, worker, build_provenance(), log), 1u) << log.str();
  EXPECT_TRUE(is_complete_run(run_path(sweep, sweep.runs[0])));
  EXPECT_EQ(run_sweep(sweep, worker, build_provenance(), log), 0u) << log.str();
  // A worker that finds a run complete after claiming it leaves no claim.
  EXPECT_EQ(clear_claims(sweep), 0u);
  // A claim whose worker still runs (here: this process) is live and kept.
  const std::string live = run_path(sweep, sweep.runs[1]) + ".claim";
  std::ofstream(live) << ::getpid() << "\n";
  EXPECT_EQ(clear_claims(sweep), 0u);
  EXPECT_TRUE(std::filesystem::exists(live));
  std::filesystem::remove(live);
}

// One test, so that the column is prepared once per process (CTest runs
// every test in its own process).
TEST_F(ReducedColumn, PrepareCompressPulseAnalyzeCalibrateResume) {
  {
    SCOPED_TRACE("prepared samples");
    check_prepared_samples(samples_, dir_);
  }
  {
    // A lost sample is made again from its chain state, bitwise the same.
    SCOPED_TRACE("preparation resumes");
    const std::string lost = sample_path(*dir_, kLow);
    const Simulation before = load_checkpoint(lost, 1);
    std::filesystem::remove(lost);
    prepare_samples(*spec_, *dir_, build_provenance());
    const Simulation after = load_checkpoint(lost, 1);
    EXPECT_EQ(after.spheres().position, before.spheres().position);
    EXPECT_EQ(after.piston().y, before.piston().y);
  }
  {
    SCOPED_TRACE("compressions, pulses, analysis, calibration");
    check_pipeline(dir_);
  }
  {
    SCOPED_TRACE("resume");
    check_resume(dir_);
  }
  {
    SCOPED_TRACE("sweep workers");
    check_sweep_workers(dir_);
  }
}

}  // namespace
}  // namespace impact::dem::experiments
