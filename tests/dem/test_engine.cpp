// Engine-level guarantees: thread-count independence and exact restart.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <utility>

#include "dem_test_util.hpp"
#include "impact/dem/checkpoint.hpp"
#include "impact/dem/simulation.hpp"

namespace impact::dem {
namespace {

using testing::bitwise_equal;

// 120 spheres in a dense lattice with random velocities under gravity, a
// piston coming down at constant speed: every kind of contact, rebuilds
// (small skin) and periodic wraps within 2000 steps.
Simulation busy_system(int threads, double skin = 2e-4) {
  SimulationParams p = testing::quiet_params(2e-6);
  p.gravity = Vec3(0, -9.81, 0);
  p.threads = threads;
  p.skin = skin;
  p.contact.restitution = 0.3;
  p.drag = 0.01;
  System sys = testing::dense_lattice(120, 0.1, 4, 0.5, 11);
  double top = 0.0;
  for (std::size_t i = 0; i < sys.spheres.size(); ++i) {
    top = std::max(top, sys.spheres.position[i].y() + sys.spheres.radius[i]);
  }
  sys.piston.mode = PistonMode::kPrescribedVelocity;
  sys.piston.y = top + 0.001;
  sys.piston.velocity = -1.0;
  p.collision_speed = 2.0;
  return Simulation(std::move(sys), p);
}

void expect_same_state(const Simulation& a, const Simulation& b) {
  EXPECT_TRUE(bitwise_equal(a.spheres().position, b.spheres().position));
  EXPECT_TRUE(bitwise_equal(a.spheres().velocity, b.spheres().velocity));
  EXPECT_TRUE(bitwise_equal(a.spheres().spin, b.spheres().spin));
  EXPECT_TRUE(bitwise_equal(a.spheres().force, b.spheres().force));
  // the contact histories too (the same list, so the same pair order)
  const PairArrays &pa = a.neighbor_list().pairs(), &pb = b.neighbor_list().pairs();
  EXPECT_EQ(pa.spring, pb.spring);
  EXPECT_EQ(pa.touching, pb.touching);
  EXPECT_EQ(a.piston().y, b.piston().y);
  EXPECT_EQ(a.piston().force, b.piston().force);
  EXPECT_EQ(a.time(), b.time());
  EXPECT_EQ(a.step_count(), b.step_count());
}

// Forces are computed per pair into separate slots and summed per sphere in
// ascending pair order; no floating-point sum depends on how the work is
// split, so 1 and 2 threads agree bit for bit.
TEST(Determinism, OneAndTwoThreadsGiveBitwiseIdenticalTrajectories) {
  Simulation one = busy_system(1);
  Simulation two = busy_system(2);
  one.run(2000);
  two.run(2000);
  EXPECT_GT(one.neighbor_list().builds(), 5);
  // (the rebuilds found due after a speculative pair loop: its undo is
  // covered)
  EXPECT_GT(two.undone_pair_loops(), 0);
  EXPECT_GT(one.contacts().size(), 20u);
  expect_same_state(one, two);
}

// The same on the benchmark bed (3120 spheres, ~9900 pairs: every one of
// the kForceRanges pair ranges is busy, so the threads' split moves with
// their timings), carrying a pulse from the piston, run with 1, 2, 3 and 4
// threads (middle threads with neighbours on both sides) and with the
// thread count changed half-way; the steps are taken both by run() and by
// step().
TEST(Determinism, BenchBedGivesBitwiseIdenticalTrajectoriesForAnyThreadCount) {
  const std::string bed = std::string(IMPACT_DATA_DIR) + "/dem/column_1kPa.h5";
  auto pulse = [&](int threads, int later_threads) {
    Simulation sim = load_checkpoint(bed, threads);
    sim.kick_piston(-1.0);
    sim.run(150);
    sim.step();
    sim.set_threads(later_threads);
    sim.run(149);
    return sim;
  };
  const Simulation one = pulse(1, 1);
  EXPECT_GT(one.contacts().size(), 5000u);
  for (const auto& [threads, later] :
       {std::pair{2, 2}, std::pair{3, 3}, std::pair{4, 4}, std::pair{2, 1}}) {
    SCOPED_TRACE(::testing::Message() << threads << " then " << later << " threads");
    const Simulation many = pulse(threads, later);
    expect_same_state(one, many);
    // (the pulse makes a list update due after a speculative pair loop, in
    // the second half: its undo is covered)
    if (later > 1) {
      EXPECT_GT(many.undone_pair_loops(), 0);
    }
  }
}

// A checkpoint holds the springs, the list's reference positions and the
// last forces; the restarted run rebuilds at the same steps and continues
// bit for bit. The piston is switched to free mode half-way to cover it.
TEST(Checkpoint, RestartContinuesBitwiseIdentically) {
  const std::string path = std::string(IMPACT_BINARY_DIR) + "/dem_restart_test.h5";
  Simulation straight = busy_system(1);
  straight.run(1500);
  straight.set_piston_free(-20.0);
  straight.run(10);
  save_checkpoint(straight, path);
  straight.run(1500);
  Simulation restarted = load_checkpoint(path, 2);
  EXPECT_EQ(restarted.step_count(), 1510);
  restarted.run(1500);
  expect_same_state(straight, restarted);
  EXPECT_EQ(straight.contacts().size(), restarted.contacts().size());
  std::remove(path.c_str());
}

// Diagnostics the experiments rely on: contact list with branch vectors,
// wall forces, kinetic energies.
TEST(Diagnostics, ContactsAndEnergiesAreConsistent) {
  Simulation sim = busy_system(1);
  sim.run(2000);
  Vec3 net = Vec3::Zero();
  int walls = 0;
  for (const Contact& c : sim.contacts()) {
    EXPECT_GT(c.overlap, 0.0);
    if (c.j >= 0) {
      const double d = c.branch.norm();
      EXPECT_NEAR(d, sim.spheres().radius[c.i] + sim.spheres().radius[c.j] - c.overlap, 1e-12);
      // contact forces are mostly along the branch (friction is bounded by mu)
      EXPECT_GE(c.force.dot(c.branch), 0.0);
    } else {
      ++walls;
      net += c.force;
    }
  }
  EXPECT_GT(walls, 0);
  const Vec3 wall_sum = -(sim.bottom_wall_force() + sim.piston_contact_force());
  EXPECT_NEAR((net - wall_sum).norm(), 0.0, 1e-9 * (1.0 + net.norm()));
  const KineticEnergy ke = sim.kinetic_energy();
  EXPECT_GT(ke.translational, 0.0);
  EXPECT_GT(ke.rotational, 0.0);
}

}  // namespace
}  // namespace impact::dem

namespace impact::dem {
namespace {

// The cell-based Verlet list must hold exactly the pairs an O(N^2)
// minimum-image search finds within r_i + r_j + skin (7 x 7 periodic cells
// here, so the wrap-around neighbour cells are exercised).
TEST(NeighborList, MatchesBruteForceMinimumImageSearch) {
  SimulationParams p = testing::quiet_params(1e-7);
  p.skin = 0.002;
  System sys = testing::random_lattice(400, 0.1, 0.004, 0.006, 0.0, 5);
  // shift each layer (64 spheres) by a different amount, so that the lattice
  // is not aligned with the cells; rows wrap around the periodic boundary
  for (std::size_t i = 0; i < sys.spheres.size(); ++i) {
    Vec3& x = sys.spheres.position[i];
    x.x() = std::fmod(x.x() + 0.0371 * static_cast<double>(i / 64), 0.1);
    x.z() = std::fmod(x.z() + 0.0213 * static_cast<double>(i / 64), 0.1);
  }
  Simulation sim(std::move(sys), p);
  const Spheres& s = sim.spheres();
  std::vector<std::uint64_t> expected, found;
  for (std::size_t i = 0; i < s.size(); ++i) {
    for (std::size_t j = i + 1; j < s.size(); ++j) {
      Vec3 d = s.position[i] - s.position[j];
      d.x() += minimum_image_shift(d.x(), 0.1);
      d.z() += minimum_image_shift(d.z(), 0.1);
      const double cut = s.radius[i] + s.radius[j] + p.skin;
      if (d.squaredNorm() < cut * cut) {
        expected.push_back(
            PairArrays::key(static_cast<std::int32_t>(i), static_cast<std::int32_t>(j)));
      }
    }
  }
  const PairArrays& pairs = sim.neighbor_list().pairs();
  for (std::size_t q = 0; q < pairs.size(); ++q)
    found.push_back(PairArrays::key(pairs.i[q], pairs.j[q]));
  EXPECT_GT(expected.size(), 100u);
  EXPECT_EQ(found, expected);  // both in ascending (i, j) order
}

// The near list (neighbor_list.hpp) may leave out only pairs that are
// certainly open: after every step of the busy system (rebuilds, wraps, a
// moving piston), every Verlet pair that overlaps at the positions the forces
// were evaluated at must be on it. The check is exact (no tolerance): a pair
// left off with a positive overlap would lose its force. The list must also
// be shorter than the Verlet list most of the time, or the test would prove
// nothing: with the small skin of busy_system the spheres are too fast for
// that (the margin is clamped to the skin), so the skin is 2 mm here.
TEST(NeighborList, NearListHoldsEveryOverlappingPair) {
  Simulation sim = busy_system(1, 2e-3);
  std::size_t missing = 0, shorter = 0, steps = 0;
  sim.add_observer(1, [&](const Simulation& s) {
    const PairArrays& pairs = s.neighbor_list().pairs();
    const std::vector<std::int32_t>& near = s.neighbor_list().near();
    const auto& x = s.spheres().position;
    const auto& r = s.spheres().radius;
    for (std::size_t p = 0; p < pairs.size(); ++p) {
      const double sum_r = r[pairs.i[p]] + r[pairs.j[p]];
      if (pairs.separation(p, x).squaredNorm() < sum_r * sum_r &&
          !std::binary_search(near.begin(), near.end(), static_cast<std::int32_t>(p))) {
        ++missing;
      }
    }
    if (near.size() < pairs.size()) ++shorter;
    ++steps;
  });
  sim.run(600);
  // Calm the bed (the margin shrinks with the speeds), then drive the piston
  // into it: the margin was set for the calm bed, so only the displacement
  // check can keep the list complete.
  sim.set_piston_velocity(0.0);
  sim.set_gravity(Vec3::Zero());
  sim.set_drag(50.0);
  sim.zero_velocities();
  sim.run(900);
  sim.set_drag(0.01);
  sim.set_piston_velocity(-2.0);
  sim.run(500);
  EXPECT_EQ(missing, 0u);
  EXPECT_GT(shorter, steps / 2);
  EXPECT_GT(sim.neighbor_list().builds(), 1);
}

// run(n) writes the pair results only on the steps they can be read; the
// trajectory and the contacts it ends with are those of n calls of step().
TEST(Simulation, RunMatchesRepeatedSteps) {
  Simulation by_run = busy_system(1);
  Simulation by_step = busy_system(1);
  by_run.run(700);
  for (int k = 0; k < 700; ++k) by_step.step();
  expect_same_state(by_run, by_step);
  const std::vector<Contact> a = by_run.contacts(), b = by_step.contacts();
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t k = 0; k < a.size(); ++k) {
    EXPECT_EQ(a[k].i, b[k].i);
    EXPECT_EQ(a[k].j, b[k].j);
    EXPECT_TRUE(a[k].force == b[k].force);
    EXPECT_EQ(a[k].overlap, b[k].overlap);
  }
}

// The constructor evaluates the forces of the initial state: two spheres
// that start overlapping (by 0.5% of the radius, inside the tolerance) are
// in contact before the first step, with the Hertz force k_n xi^(3/2) (no
// dashpot at rest), equal and opposite on the two spheres.
TEST(Simulation, InitialForcesAreEvaluatedAtConstruction) {
  SimulationParams p = testing::quiet_params(1e-7);
  p.gravity = Vec3::Zero();
  System sys;
  const double r = 0.01, xi = 0.005 * r;
  sys.spheres.add(Vec3(0.05, 0.05, 0.05), r, 3200.0);
  sys.spheres.add(Vec3(0.05 + 2.0 * r - xi, 0.05, 0.05), r, 3200.0);
  const Simulation sim(std::move(sys), p);
  const std::vector<Contact> contacts = sim.contacts();
  ASSERT_EQ(contacts.size(), 1u);
  const double kn = sim.contact_model().normal_stiffness(effective_radius(r, r));
  // the overlap is r_i + r_j - |d| in floating point: relative 1e-9 covers its rounding
  EXPECT_NEAR(contacts[0].overlap, xi, 1e-9 * xi);
  EXPECT_NEAR(-contacts[0].force.x(), kn * std::pow(xi, 1.5), 1e-6 * kn * std::pow(xi, 1.5));
  EXPECT_TRUE(sim.spheres().force[0] == -sim.spheres().force[1]);
}

// Observers run at their interval; kick_piston gives the piston a velocity
// and leaves it free.
TEST(Simulation, ObserversAndPistonKick) {
  Simulation sim = busy_system(1);
  int calls = 0;
  std::int64_t last = -1;
  sim.add_observer(7, [&](const Simulation& s) {
    ++calls;
    last = s.step_count();
  });
  sim.run(50);
  EXPECT_EQ(calls, 7);
  EXPECT_EQ(last, 49);
  sim.kick_piston(-0.3);
  EXPECT_EQ(sim.piston().mode, PistonMode::kFree);
  sim.step();
  EXPECT_NEAR(sim.piston().velocity, -0.3, 0.05);
}

}  // namespace
}  // namespace impact::dem
