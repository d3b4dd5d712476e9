// The step loop: forces from contact_model.hpp, integration from
// integrator.hpp, neighbours from neighbor_list.hpp, on the System of
// system.hpp, with observers called every n steps.
//
// One step (velocity Verlet):
//   1. half kick + drift of every sphere and of a free piston;
//   2. rebuild the Verlet list if any sphere, or the piston, has moved more
//      than half the skin since the last build (positions are then wrapped
//      into the periodic box), or else remake its near list when due
//      (neighbor_list.hpp);
//   3. contact forces of every pair on the near list (the others are
//      certainly open), added to its two spheres' sums; the Verlet list is
//      split into kForceRanges fixed ranges, each with its own sums over the
//      window of spheres its pairs touch, summed in ascending pair order;
//   4. per sphere: the range sums added in range order, its bottom-wall and
//      piston contacts, gravity and the Stokes-like drag -c v, then the
//      second half kick;
//   5. the piston's contact force, summed over the spheres near it in index
//      order, and its second half kick.
// run(n) takes the steps up to the next one an observer sees in one OpenMP
// parallel region, and fuses step 4 of one step with step 1 of the next
// (sphere by sphere, the same operations in the same order). Each range
// owns the spheres from its first pair's i on, and a thread runs steps 3 and
// 4 for the same ranges (work_sharing.hpp: contiguous runs, sized from the
// threads' measured speeds), so that a sphere's data stays in one core's
// cache. Each thread runs the serial parts (step 5, the piston's part of
// step 1, the checks of step 2) itself on its own copy of the state they
// change, and only a list update, when due, is made by one thread. Without
// one the threads never all meet: a thread waits for another only for data
// it needs (team_barrier.hpp; Simulation::advance), and on several threads
// it runs step 3 speculatively before the checks of step 2, undoing it in
// the rare step where they find a list update due; the pair loop reads the
// springs from one buffer and writes them to another so that it can be
// undone. Every floating-point sum is taken in an order fixed by the pair
// list and kForceRanges, never by the threads, and the loop that counts
// always runs on the list a serial run would use, so trajectories are
// bitwise the same for any number of OpenMP threads. The pair loop uses at
// most kForceRanges threads.
//
// Bad input (non-positive radius, density, modulus or time step; Poisson
// ratio outside (-1, 0.5); initial overlaps beyond a tolerance; a time step
// that resolves the shortest Hertz collision in fewer than
// min_steps_per_collision steps) throws impact::InputError.
#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "impact/dem/contact_model.hpp"
#include "impact/dem/neighbor_list.hpp"
#include "impact/dem/system.hpp"
#include "impact/dem/team_barrier.hpp"
#include "impact/dem/work_sharing.hpp"

namespace impact::dem {

// Pair ranges with their own per-sphere force sums (step 3 above): the most
// threads the pair loop can use, and its unit of load balance. Fixed,
// because the grouping is part of the summation order and so of the
// trajectory.
inline constexpr int kForceRanges = 32;

// One sphere's pair-force and torque sums in a pair range: x, y, z and a
// fourth lane that stays zero, so that the pair loop adds a pair's three
// components with one 4-lane operation (GCC/Clang vector extension), and a
// sphere's sums fill one cache line.
using Lanes4 = double __attribute__((vector_size(32)));
struct alignas(64) SphereSums {
  Lanes4 force, torque;
};

// The near list (neighbor_list.hpp): remade every kNearPeriod steps with a
// margin from the spheres' speed, at least kMinNearGapFraction of the skin
// (Simulation::update_near). They change no result, only the cost.
inline constexpr std::int64_t kNearPeriod = 100;
inline constexpr double kMinNearGapFraction = 1e-4;

struct SimulationParams {
  Material material;
  ContactParams contact;
  double time_step = 2e-7;               // dt [s]; the paper's run value
  Vec3 gravity = Vec3(0.0, -9.81, 0.0);  // [m/s^2]; y is up
  double drag = 0.0;                     // c [kg/s]: f = -c v on every sphere
  double skin = 1e-3;                    // Verlet skin [m]
  int threads = 0;                       // OpenMP threads; 0: the OpenMP default
  double max_initial_overlap = 0.01;  // initial overlap tolerance, fraction of the smaller radius
  double collision_speed = 1.0;       // impact speed [m/s] at which dt is checked
  double min_steps_per_collision = 20.0;  // refuse dt resolving a collision in fewer steps
};

// Marks a wall in Contact::j.
inline constexpr std::int32_t kBottomWall = -1;
inline constexpr std::int32_t kPistonWall = -2;

// A contact as the stress and force diagnostics need it.
struct Contact {
  std::int32_t i;  // sphere
  std::int32_t j;  // other sphere (> i), or kBottomWall / kPistonWall
  Vec3 force;      // force on i (on j it is -force) [N]
  Vec3 branch;  // from j's centre (nearest periodic image) or the wall contact point to i's centre
  double overlap;  // xi [m]
};

struct KineticEnergy {
  double translational = 0.0;  // sum 1/2 m v^2 [J]
  double rotational = 0.0;     // sum 1/2 I w^2 [J]
  double total() const { return translational + rotational; }
};

class Simulation {
 public:
  using Observer = std::function<void(const Simulation&)>;

  // Validates `system` and `params` (InputError on bad input), builds the
  // neighbour list and evaluates the initial forces.
  Simulation(System system, const SimulationParams& params);

  void step();
  // `steps` steps. Trajectories are the same as `steps` calls of step(); the
  // per-pair results behind contacts() and the checkpoint are written only
  // where someone can read them (the last step and the steps an observer
  // sees), which saves a cache line per contact on the other steps.
  void run(std::int64_t steps);
  // Calls `observer` after every `every`-th step (step count % every == 0).
  void add_observer(std::int64_t every, Observer observer);

  const System& system() const { return system_; }
  const Spheres& spheres() const { return system_.spheres; }
  const Piston& piston() const { return system_.piston; }
  const SimulationParams& params() const { return params_; }
  const ContactModel& contact_model() const { return model_; }
  const NeighborList& neighbor_list() const { return list_; }
  double time() const { return system_.time; }
  std::int64_t step_count() const { return system_.step; }
  int threads() const { return threads_; }
  // Speculative pair loops undone because a list update was due (advance; a
  // cost, no effect on the trajectory).
  std::int64_t undone_pair_loops() const { return undone_pair_loops_; }

  // Every contact (overlap > 0) of the last force evaluation: sphere pairs in
  // pair order, then bottom-wall and piston contacts in sphere order.
  std::vector<Contact> contacts() const;
  template <class Visitor>
  void visit_contacts(Visitor&& visit) const;

  // Total force the spheres exert on the bottom wall / on the piston
  // (contacts only; y < 0 on the wall and y > 0 on the piston when loaded).
  Vec3 bottom_wall_force() const;
  Vec3 piston_contact_force() const;
  KineticEnergy kinetic_energy() const;
  double piston_kinetic_energy() const;
  // Largest overlap xi / min(r_i, r_j) among current contacts (walls included).
  double max_relative_overlap() const;

  // Controls. Each keeps the state and re-evaluates forces before the next step.
  void set_gravity(const Vec3& g);
  void set_drag(double c);
  void set_restitution(double e);  // at the same reference speed
  void set_time_step(double dt);   // checked against the Hertz contact time
  void set_threads(int threads);
  void set_skin(double skin);    // rebuilds the neighbour list
  void set_friction(double mu);  // the springs are kept; the next step truncates them
  // The piston's thickness and density (hence its mass); state unchanged.
  void set_piston_slab(double thickness, double density);
  // The time-step check's impact speed and minimum steps per collision.
  void set_collision_check(double collision_speed, double min_steps);
  // Piston: placed with its contact plane at height y and then...
  void set_piston_free(double applied_force);  // ...free under the applied force and gravity
  void set_piston_velocity(double v);          // ...held at constant velocity v
  void kick_piston(double v);                  // ...given velocity v, then free
  void place_piston(double y);                 // moves the plane to y (velocity zero)
  void remove_piston();
  // Zeroes all sphere velocities and spins (used while settling).
  void zero_velocities();

 private:
  friend void save_checkpoint(const Simulation& simulation, const std::string& path);
  friend Simulation load_checkpoint(const std::string& path, int threads);
  struct Restored {};
  Simulation(Restored, System system, const SimulationParams& params);

  void validate_system() const;
  void check_time_step() const;
  void check_initial_overlaps() const;
  void use_threads(int threads);
  void update_sphere_constants();
  void update_weights();
  void rebuild();
  void build_lists();
  void update_near();
  void update_candidates();
  void update_force_ranges();
  // The largest squared displacements of the spheres from the Verlet list's
  // and from the near list's positions.
  struct Displacement {
    double verlet2 = 0.0, near2 = 0.0;
  };
  // The state the serial part of a step changes, of which every thread of
  // the step loop keeps its own copy (advance), and the list update it finds
  // due.
  struct StepState {
    Piston piston;
    std::int64_t near_steps;
    double near_moved2;
  };
  enum class ListUpdate { kNone, kNear, kRebuild };
  // `count` steps; the pair results (PairResult) are written on the last.
  void advance(std::int64_t count);
  Displacement combined_displacement(int slot) const;
  ListUpdate start_step(StepState& state, const Displacement& moved) const;
  bool may_speculate(const StepState& state, bool last) const;
  void commit(const StepState& state);
  void finish_step();
  void advance_clock();
  bool observer_due(std::int64_t step) const;
  void notify_observers();
  template <class Body>
  void in_parallel(Body&& body);
  void evaluate_forces(double spring_dt, bool kick);
  // What a pair loop writes besides the springs and sums: the pair results
  // (kRecord), or an undo log of the springs (kSpeculative).
  enum class PairMode { kPlain, kRecord, kSpeculative };
  // Where a pair loop reads the springs (in), writes them (out: the same
  // array when the springs are updated in place: on one thread, and in
  // evaluate_forces), and the other buffer (see advance).
  struct SpringBuffers {
    double* in;
    double* out;
    double* other;
  };
  SpringBuffers spring_buffers(int current);
  // An entry of a speculative pair loop's undo log: a pair whose contact
  // the loop opened or closed, with its contact flag and its spring before.
  struct SpringUndo {
    double spring[3];
    std::int32_t pair;
    std::uint8_t touching;
  };
  void pair_loop(double spring_dt, PairMode mode, int current);
  template <bool kTsuji, PairMode kMode>
  void pair_forces(double spring_dt, double damping_scale, const SpringBuffers& springs);
  // (log: kSpeculative's undo log, of which `logged` entries are used)
  template <bool kTsuji, PairMode kMode>
  void pair_range_forces(std::size_t r, double spring_dt, double damping_scale,
                         const SpringBuffers& springs, SpringUndo* log, std::size_t& logged);
  void undo_speculation(int current);
  template <bool kTsuji>
  void wall_forces(std::size_t i, double spring_dt, double damping_scale, const Piston& piston,
                   Vec3& force, Vec3& torque);
  void sphere_forces(double spring_dt, double damping_scale, const Piston& piston, bool kick,
                     Displacement* next, double* piston_push);
  void first_half_step(std::size_t begin, std::size_t end, Displacement& moved);
  std::size_t spheres_reached_by_earlier_threads();
  template <class Block>
  void for_each_sphere_block(Block&& block, std::size_t from, std::size_t to);
  template <class Block>
  void range_sphere_blocks(std::size_t r, Block& block, std::size_t from, std::size_t to);
  void piston_forces_and_kick(Piston& piston, bool kick, const double* piston_push) const;
  Piston& controlled_piston(double value, const char* what);

  System system_;
  SimulationParams params_;
  ContactModel model_;
  NeighborList list_;
  int threads_ = 1;
  // the pair ranges among the threads (the per-sphere pass follows the pair
  // loop's split)
  WorkSharing work_;
  // The step loop's synchronisation (advance): a thread's pair loop done
  // (pair_done_); its spheres that earlier threads' pair ranges reach
  // moved (boundary_done_); its per-sphere pass done (step_done_); and a
  // barrier for the list updates (barrier_).
  TeamBarrier pair_done_, boundary_done_, step_done_, barrier_;
  std::array<TeamBarrier*, 4> team_barriers() {
    return {&pair_done_, &boundary_done_, &step_done_, &barrier_};
  }
  // each thread's largest displacements at a step, in two slots (for
  // positions of even and odd steps: one is read while the next is
  // written), one cache line per thread
  struct alignas(64) ThreadDisplacement {
    Displacement moved[2];
  };
  std::vector<ThreadDisplacement> moved_;
  // The y component of each piston contact's force on its sphere, in two
  // slots like moved_, for the piston's sum while the next is made.
  std::vector<double> piston_push_[2];
  // Each thread's undo log of a speculative pair loop (advance).
  struct alignas(64) ThreadUndo {
    std::vector<SpringUndo> log;
    std::size_t used = 0;
  };
  std::vector<ThreadUndo> undo_;
  bool forces_stale_ = true;
  std::int64_t undone_pair_loops_ = 0;

  // Each pair range's window of spheres [first_sphere, end_sphere) (those
  // its pairs touch), where its sums over them start in range_sums_, the
  // spheres [own_begin, own_end) it owns in the per-sphere passes (from its
  // first pair's i on), and the first range whose window reaches those.
  struct ForceRange {
    std::size_t first_sphere = 0, end_sphere = 0, offset = 0;
    std::size_t own_begin = 0, own_end = 0, first_reaching = 0;
  };
  ForceRange ranges_[kForceRanges];
  std::vector<SphereSums> range_sums_;
  // per-component (3 per sphere) constants: 1/m, 1/I, the weight m g
  std::vector<double> inv_mass_, inv_inertia_, weight_;
  // per-sphere constants of the wall contacts
  std::vector<double> wall_kn_, bottom_damping_base_, piston_damping_base_;
  // reference positions of the last build
  std::vector<Vec3> reference_;
  double piston_reference_y_ = 0.0;
  // steps since the near list was made, and the largest squared displacement
  // from its positions at the last step
  std::int64_t near_steps_ = 0;
  double near_moved2_ = 0.0;
  // wall contacts, per sphere; flags: 1 near the bottom, 2 near the piston
  std::vector<std::uint8_t> near_wall_;
  std::vector<std::int32_t> bottom_candidates_, piston_candidates_;
  std::vector<Vec3> bottom_spring_, piston_spring_, bottom_force_, piston_force_;
  std::vector<double> bottom_overlap_, piston_overlap_;

  struct ObserverEntry {
    std::int64_t every;
    Observer observer;
  };
  std::vector<ObserverEntry> observers_;
};

template <class Visitor>
void Simulation::visit_contacts(Visitor&& visit) const {
  const PairArrays& pairs = list_.pairs();
  const auto& x = system_.spheres.position;
  for (std::size_t p = 0; p < pairs.size(); ++p) {
    const PairResult& res = pairs.result[p];
    if (res.half_overlap <= 0.0) continue;
    visit(Contact{pairs.i[p], pairs.j[p], res.force_on_i(), pairs.separation(p, x),
                  2.0 * res.half_overlap});
  }
  const auto& r = system_.spheres.radius;
  for (const std::int32_t i : bottom_candidates_) {
    if (bottom_overlap_[i] <= 0.0) continue;
    visit(Contact{i, kBottomWall, bottom_force_[i], Vec3(0.0, r[i] - bottom_overlap_[i], 0.0),
                  bottom_overlap_[i]});
  }
  for (const std::int32_t i : piston_candidates_) {
    if (piston_overlap_[i] <= 0.0) continue;
    visit(Contact{i, kPistonWall, piston_force_[i], Vec3(0.0, -(r[i] - piston_overlap_[i]), 0.0),
                  piston_overlap_[i]});
  }
}

}  // namespace impact::dem
