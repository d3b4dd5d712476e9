// The tangential spring: tangent plane, Coulomb cone, angular momentum, and
// periodic images.
#include <gtest/gtest.h>

#include <cmath>

#include "dem_test_util.hpp"
#include "impact/dem/simulation.hpp"

namespace impact::dem {
namespace {

using testing::quiet_params;

// Unit normal (from j to i) and force on i of listed pair q.
std::pair<Vec3, Vec3> pair_normal_and_force(const Simulation& sim, std::size_t q) {
  const PairArrays& pairs = sim.neighbor_list().pairs();
  const Spheres& s = sim.spheres();
  return {pairs.separation(q, s.position).normalized(), pairs.result[q].force_on_i()};
}

// Two spheres far from the walls in a 20 cm box, no gravity.
SimulationParams pair_params(double mu, double e) {
  SimulationParams p = quiet_params(2e-7);
  p.contact.friction = mu;
  p.contact.restitution = e;
  return p;
}

Vec3 angular_momentum(const Simulation& sim) {
  const Spheres& s = sim.spheres();
  Vec3 total = Vec3::Zero();
  for (std::size_t i = 0; i < s.size(); ++i) {
    total += s.mass[i] * s.position[i].cross(s.velocity[i]) + s.inertia[i] * s.spin[i];
  }
  return total;
}

// Oblique, spinning collision: the elongation is rotated into the tangent
// plane every step, so s.n vanishes to rounding (1e-12 of |s|); the
// truncation keeps |f_t| <= mu f_n up to rounding (1e-12 relative).
TEST(TangentialSpring, StaysInTangentPlaneAndInsideCoulombCone) {
  const SimulationParams p = pair_params(0.3, 0.5);
  System sys;
  sys.box.lx = sys.box.lz = 0.2;
  sys.spheres.add(Vec3(0.08, 0.5, 0.1), 0.01, 3200.0, Vec3(0.4, 0.1, -0.2), Vec3(10, -30, 50));
  sys.spheres.add(Vec3(0.1, 0.5 + 0.012, 0.1 + 0.003), 0.011, 3200.0, Vec3(-0.4, 0, 0.1),
                  Vec3(0, 20, 0));
  Simulation sim(std::move(sys), p);
  int contact_steps = 0, sliding_steps = 0;
  for (int k = 0; k < 20'000; ++k) {
    sim.step();
    const PairArrays& pairs = sim.neighbor_list().pairs();
    for (std::size_t q = 0; q < pairs.size(); ++q) {
      if (pairs.result[q].half_overlap <= 0.0) continue;
      ++contact_steps;
      const auto [n, f] = pair_normal_and_force(sim, q);
      const Vec3 spring(pairs.spring[3 * q], pairs.spring[3 * q + 1], pairs.spring[3 * q + 2]);
      const double fn = f.dot(n);
      const Vec3 ft = f - fn * n;
      EXPECT_LE(std::abs(spring.dot(n)), 1e-12 * spring.norm() + 1e-300);
      EXPECT_GE(fn, 0.0);
      EXPECT_LE(ft.norm(), 0.3 * fn * (1.0 + 1e-12) + 1e-300);
      sliding_steps += ft.norm() > 0.3 * fn * (1.0 - 1e-9);
    }
  }
  EXPECT_GT(contact_steps, 100);
  EXPECT_GT(sliding_steps, 0);              // the cone was reached...
  EXPECT_LT(sliding_steps, contact_steps);  // ...and not always
}

// Two spheres pressed together by a slow approach, one spinning, no
// external forces: friction sticks and transfers spin. The contact torques
// act at the contact point (a_1 + a_2 = |x_1 - x_2|), so the total torque
// vanishes and angular momentum is conserved to rounding: 20000 steps of
// ~1e-16 relative error each, accumulated, allow 1e-10 relative.
TEST(TangentialSpring, StickingPairConservesAngularMomentum) {
  const SimulationParams p = pair_params(0.8, 0.9);
  System sys;
  sys.box.lx = sys.box.lz = 0.2;
  sys.spheres.add(Vec3(0.1, 0.5, 0.1), 0.01, 3200.0, Vec3(0.002, 0, 0.0001), Vec3(0, 0, 3.0));
  const double d = 0.0201 - 1e-7, dy = 0.001;  // overlap 1e-7 m
  sys.spheres.add(Vec3(0.1 + std::sqrt(d * d - dy * dy), 0.5 + dy, 0.1), 0.0101, 3200.0,
                  Vec3(-0.002, 0.0002, 0), Vec3(1.0, 0, 0));
  Simulation sim(std::move(sys), p);
  const Vec3 before = angular_momentum(sim);
  int sticking = 0;
  for (int k = 0; k < 20'000; ++k) {
    sim.step();
    const PairArrays& pairs = sim.neighbor_list().pairs();
    if (pairs.size() == 1 && pairs.result[0].half_overlap > 0.0) {
      const auto [n, f] = pair_normal_and_force(sim, 0);
      const double fn = f.dot(n);
      sticking += (f - fn * n).norm() < 0.8 * fn * (1.0 - 1e-9);
    }
  }
  EXPECT_GT(sticking, 20);
  const Vec3 after = angular_momentum(sim);
  EXPECT_LE((after - before).norm(), 1e-10 * before.norm());
}

// Runs a pair with tangential motion and spin, translated by `offset` in x
// and z, and returns the force on sphere 0 at each step.
std::vector<Vec3> pair_forces(double offset, int steps) {
  SimulationParams p = quiet_params(2e-7);
  p.skin = 2e-5;  // frequent rebuilds, so positions are wrapped while in contact
  p.contact.friction = 0.5;
  System sys;
  sys.box.lx = sys.box.lz = 0.1;
  auto wrap = [](double x) { return x - 0.1 * std::floor(x / 0.1); };
  const Vec3 drift(0.3, 0, 0.2);
  sys.spheres.add(Vec3(wrap(0.05 + offset), 0.3, wrap(0.05 + offset)), 0.01, 3200.0,
                  drift + Vec3(0.05, 0.01, 0), Vec3(0, 0, 20));
  sys.spheres.add(Vec3(wrap(0.05 + offset + 0.0199), 0.3 + 0.002, wrap(0.05 + offset + 0.001)),
                  0.0101, 3200.0, drift + Vec3(-0.05, 0, 0.02), Vec3(5, 0, 0));
  Simulation sim(std::move(sys), p);
  std::vector<Vec3> out;
  for (int k = 0; k < steps; ++k) {
    sim.step();
    out.push_back(sim.spheres().force[0]);
  }
  return out;
}

// The same pair inside the box and straddling (then crossing) the periodic
// boundary: the periodic image is found, springs survive the wraps, and the
// forces agree. Positions differ by a translation, so rounding differs: the
// forces agree to 1e-6 relative to the peak force (Hertz forces amplify the
// 1e-17 m position rounding by k_n sqrt(xi) / f ~ 1/xi ~ 1e5).
TEST(PeriodicBox, ContactAcrossTheBoundaryMatchesTheInteriorOne) {
  const int steps = 3000;
  const std::vector<Vec3> inside = pair_forces(0.0, steps);
  const std::vector<Vec3> straddling = pair_forces(0.04, steps);
  double peak = 0.0;
  for (const Vec3& f : inside) peak = std::max(peak, f.norm());
  ASSERT_GT(peak, 1.0);
  for (int k = 0; k < steps; ++k) {
    EXPECT_LE((inside[k] - straddling[k]).norm(), 1e-6 * peak) << "step " << k;
  }
}

}  // namespace
}  // namespace impact::dem
