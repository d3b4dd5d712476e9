// The front criterion, v_w, P_s and the pulse analysis on synthetic runs
// whose answers are known.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "impact/dem/experiments/analysis.hpp"

namespace impact::dem::experiments {
namespace {

// A run record on 10 slices of 5 cm (column 0.48 m, top slice 9), samples
// every `dt` from t0 = 0.5 s, each filled by `fill(sample, t)`.
template <class Fill>
RunRecord synthetic_run(const std::string& kind, std::size_t samples, double dt, Fill fill) {
  RunRecord run;
  run.parameters.id = "synthetic";
  run.parameters.kind = kind;
  run.parameters.start_time = 0.5;
  run.parameters.initial_height = 0.48;
  run.parameters.box_area = 0.0225;
  run.parameters.slice_thickness = 0.05;
  run.grid = SliceGrid::covering(0.48, 0.05, 0.0225);
  for (std::size_t s = 0; s < samples; ++s) {
    Sample sample;
    sample.time = 0.5 + static_cast<double>(s) * dt;
    const std::size_t n = run.grid.count;
    sample.kinetic_translational.assign(n, 0.0);
    sample.kinetic_rotational.assign(n, 0.0);
    sample.mean_vertical_velocity.assign(n, 0.0);
    sample.sphere_count.assign(n, 50.0);
    sample.stress.assign(n, Tensor::Zero());
    fill(run.grid, sample, sample.time - 0.5);
    run.samples.push_back(sample);
  }
  return run;
}

TEST(FrontCriterion, ProfilesWithKnownFronts) {
  const SliceGrid grid = SliceGrid::covering(0.48, 0.05, 0.0225);
  std::vector<double> vy(grid.count, 0.0);
  // Nothing moves yet: no front.
  EXPECT_FALSE(front_height(vy, grid, 9, 0.1, 0.5).has_value());
  // Slices 6..9 move at the piston speed, 5 at 0.02 m/s (below half): the
  // crossing of 0.05 m/s between centres 0.275 and 0.325 is at
  // 0.275 + 0.05 * (0.05 - 0.02) / (0.1 - 0.02) = 0.29375 m.
  for (std::size_t k = 6; k < 10; ++k) vy[k] = -0.1;
  vy[5] = -0.02;
  EXPECT_NEAR(*front_height(vy, grid, 9, 0.1, 0.5), 0.29375, 1e-12);
  // Everything moves: the front has reached the wall.
  std::fill(vy.begin(), vy.end(), -0.1);
  EXPECT_EQ(*front_height(vy, grid, 9, 0.1, 0.5), 0.0);
}

// A front with a linear velocity ramp 0.1 m wide moving down at 50 m/s from
// the piston, P_yy = P_c + P_i = 10 + 1000 Pa behind it and P_c ahead:
// linear interpolation inside the ramp finds the front exactly, so v_w is
// 50 m/s to rounding and P_s = 1010 Pa, P_i = 1000 Pa. The horizontal
// stresses rise from 4 Pa by 400 (xx) and 500 (zz) behind it: H_s = 454 Pa
// and dH = 450 Pa, which take both components and (dH) the state at the
// first sample.
TEST(CompressionAnalysis, RecoversFrontSpeedAndStablePressure) {
  const double v_c = 0.1, v_w = 50.0;
  RunRecord run =
      synthetic_run("compression", 200, 5e-5, [&](const SliceGrid& g, Sample& s, double t) {
        const double front = 0.48 - v_w * t;
        for (std::size_t k = 0; k < g.count; ++k) {
          const double u = std::clamp((g.centre(k) - front) / 0.1 + 0.5, 0.0, 1.0);
          s.mean_vertical_velocity[k] = -v_c * u;
          const bool behind = g.centre(k) > front;
          s.stress[k](1, 1) = behind ? 1010.0 : 10.0;
          s.stress[k](0, 0) = behind ? 404.0 : 4.0;
          s.stress[k](2, 2) = behind ? 504.0 : 4.0;
        }
      });
  run.parameters.piston_speed = v_c;
  run.parameters.confining_pressure = 10.0;
  const CompressionResult r = analyze_compression(run);
  ASSERT_GE(r.front_time.size(), 50u);
  EXPECT_NEAR(r.wave_speed, v_w, 1e-6);
  EXPECT_NEAR(r.stable_pressure, 1010.0, 1e-9);
  EXPECT_NEAR(r.induced_pressure, 1000.0, 1e-9);
  EXPECT_NEAR(r.stable_horizontal_stress, 454.0, 1e-9);
  EXPECT_NEAR(r.induced_horizontal_stress, 450.0, 1e-9);
  EXPECT_GT(r.stable_cells, 0u);
  // Counted fronts lie below the centre of slice 8 and above slice 0's.
  for (const double y : r.front_height) {
    EXPECT_LE(y, 0.425);
    EXPECT_GT(y, 0.025);
  }
}

// As in a real column, the grains on the bottom wall never follow the
// piston, and once the front arrives a reflection brings the grains to rest
// from the bottom up (a front rising at v_w). The interpolated front then
// never passes the bottom slice's centre and afterwards climbs: samples stop
// counting when the front is within one slice of the bottom, so v_w is the
// incoming 50 m/s to rounding, not a mix with the rising reflection.
TEST(CompressionAnalysis, StopsAtTheBottomWallBeforeTheReflection) {
  const double v_c = 0.1, v_w = 50.0, arrival = 0.48 / v_w;
  RunRecord run =
      synthetic_run("compression", 400, 5e-5, [&](const SliceGrid& g, Sample& s, double t) {
        const double front = 0.48 - v_w * t, reflected = v_w * (t - arrival);
        for (std::size_t k = 0; k < g.count; ++k) {
          const double u = std::clamp((g.centre(k) - front) / 0.1 + 0.5, 0.0, 1.0);
          const bool at_rest = k == 0 || (t > arrival && g.centre(k) < reflected);
          s.mean_vertical_velocity[k] = at_rest ? 0.0 : -v_c * u;
        }
      });
  run.parameters.piston_speed = v_c;
  const CompressionResult r = analyze_compression(run);
  ASSERT_GE(r.front_time.size(), 50u);
  EXPECT_NEAR(r.wave_speed, v_w, 1e-6);
  for (const double t : r.front_time) EXPECT_LT(t, arrival);
}

// No motion at all: no front speed, no stable pressure.
TEST(CompressionAnalysis, NoFrontGivesNaN) {
  RunRecord run = synthetic_run("compression", 20, 5e-5, [](const SliceGrid&, Sample&, double) {});
  run.parameters.piston_speed = 0.1;
  const CompressionResult r = analyze_compression(run);
  EXPECT_TRUE(std::isnan(r.wave_speed));
  EXPECT_TRUE(std::isnan(r.stable_pressure));
  EXPECT_TRUE(std::isnan(r.stable_horizontal_stress));
  EXPECT_TRUE(std::isnan(r.induced_horizontal_stress));
}

// A Gaussian kinetic-energy peak (sigma 5 cm) leaving the top slice's centre
// (0.475 m) at t0 and moving down at 20 m/s reaches slice 0's centre after
// 0.45 / 20 = 0.0225 s; its amplitude rises in 1 ms and decays in 50 ms,
// which moves the bottom slice's maximum earlier by ~sigma_t^2 / tau =
// 1.25e-4 s, so U_p is 20 m/s within 2%. The energy lost by the arrival is
// checked against the definition evaluated independently here.
TEST(PulseAnalysis, PeakSpeedAndEnergyLoss) {
  const double U = 20.0, sigma = 0.05, rise = 1e-3, tau = 0.05, A0 = 0.01;
  auto amplitude = [&](double t) { return A0 * (1.0 - std::exp(-t / rise)) * std::exp(-t / tau); };
  RunRecord run = synthetic_run("pulse", 600, 5e-5, [&](const SliceGrid& g, Sample& s, double t) {
    const double y = 0.475 - U * t;
    for (std::size_t k = 0; k < g.count; ++k) {
      const double d = (g.centre(k) - y) / sigma;
      const double e = amplitude(t) * std::exp(-0.5 * d * d);
      s.kinetic_translational[k] = 0.8 * e;
      s.kinetic_rotational[k] = 0.2 * e;
    }
  });
  run.parameters.piston_mass = 2.88;
  run.parameters.piston_speed = 0.5;
  const PulseResult r = analyze_pulse(run);
  ASSERT_TRUE(r.arrived);
  EXPECT_NEAR(r.travel_distance, 0.45, 1e-12);
  EXPECT_NEAR(r.peak_speed / U, 1.0, 0.02);
  EXPECT_NEAR(r.impactor_energy, 0.5 * 2.88 * 0.25, 1e-12);
  EXPECT_NEAR(r.impactor_energy_per_area, 0.36 / 0.0225, 1e-9);
  EXPECT_NEAR(r.impactor_momentum_per_area, 2.88 * 0.5 / 0.0225, 1e-9);
  // The definition, evaluated from the samples.
  std::size_t arrival = 0;
  for (std::size_t s = 0; s < run.samples.size(); ++s) {
    if (run.samples[s].kinetic_energy(0) > run.samples[arrival].kinetic_energy(0)) arrival = s;
  }
  double e_max = 0.0;
  for (std::size_t s = 0; s <= arrival; ++s) {
    e_max = std::max(e_max, run.samples[s].grain_kinetic_energy());
  }
  const double e_arrival = run.samples[arrival].grain_kinetic_energy();
  EXPECT_NEAR(r.loss_vs_grains, 1.0 - e_arrival / e_max, 1e-12);
  EXPECT_NEAR(r.loss_vs_impactor, 1.0 - e_arrival / 0.36, 1e-12);
  EXPECT_GT(r.loss_vs_grains, 0.2);  // exp(-0.0225 / 0.05) = 0.64 is kept
  EXPECT_LT(r.loss_vs_grains, 0.5);
  // The peak's track runs down the column.
  EXPECT_GT(r.peak_height[40], 0.35);  // 2 ms in: near the top
  EXPECT_EQ(r.peak_height[arrival], 0.025);
}

// A peak still on its way when the data end has not arrived.
TEST(PulseAnalysis, PeakThatHasNotArrived) {
  RunRecord run = synthetic_run("pulse", 100, 5e-5, [&](const SliceGrid& g, Sample& s, double t) {
    const double y = 0.475 - 20.0 * t;  // reaches 0.375 m only
    for (std::size_t k = 0; k < g.count; ++k) {
      const double d = (g.centre(k) - y) / 0.05;
      s.kinetic_translational[k] = std::min(1.0, t / 1e-3) * std::exp(-0.5 * d * d);
    }
  });
  run.parameters.piston_mass = 2.88;
  run.parameters.piston_speed = 0.5;
  const PulseResult r = analyze_pulse(run);
  EXPECT_FALSE(r.arrived);
  EXPECT_TRUE(std::isnan(r.peak_speed));
}

}  // namespace
}  // namespace impact::dem::experiments
