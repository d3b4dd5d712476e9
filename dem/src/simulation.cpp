#include "impact/dem/simulation.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <sstream>

#include "impact/dem/integrator.hpp"
#include "impact/support/error.hpp"

namespace impact::dem {
namespace {

template <class... Parts>
[[noreturn]] void fail(const Parts&... parts) {
  std::ostringstream msg;
  (msg << ... << parts);
  throw InputError(msg.str());
}

void check_positive(double value, const char* what) {
  if (!(value > 0.0) || !std::isfinite(value)) fail(what, " must be positive, got ", value);
}

int resolve_threads(int threads) {
  if (threads < 0) fail("thread count must be >= 0 (0: OpenMP default), got ", threads);
  return threads > 0 ? threads : omp_get_max_threads();
}

}  // namespace

std::size_t Spheres::add(const Vec3& x, double r, double density, const Vec3& v, const Vec3& w) {
  const double m = density * 4.0 / 3.0 * M_PI * r * r * r;
  position.push_back(x);
  velocity.push_back(v);
  spin.push_back(w);
  force.push_back(Vec3::Zero());
  torque.push_back(Vec3::Zero());
  radius.push_back(r);
  mass.push_back(m);
  inertia.push_back(0.4 * m * r * r);
  return radius.size() - 1;
}

// ---------------------------------------------------------------------------
// Construction and validation

Simulation::Simulation(System system, const SimulationParams& params)
    : system_(std::move(system)), params_(params) {
  validate_system();
  model_ = ContactModel(params_.material, params_.contact);
  use_threads(params_.threads);
  update_sphere_constants();
  rebuild();
  check_initial_overlaps();
  check_time_step();
  // The forces of the initial state (springs are not advanced), so that the
  // diagnostics (contacts, stresses) are those of the state from the start.
  evaluate_forces(0.0, false);
  forces_stale_ = false;
}

Simulation::Simulation(Restored, System system, const SimulationParams& params)
    : system_(std::move(system)), params_(params) {
  validate_system();
  model_ = ContactModel(params_.material, params_.contact);
  use_threads(params_.threads);
  update_sphere_constants();
}

void Simulation::validate_system() const {
  const Material& mat = params_.material;
  check_positive(mat.youngs_modulus, "Young's modulus");
  check_positive(mat.density, "material density");
  if (!(mat.poisson_ratio > -1.0 && mat.poisson_ratio < 0.5)) {
    fail("Poisson ratio must lie in (-1, 0.5), got ", mat.poisson_ratio);
  }
  check_positive(params_.time_step, "time step");
  check_positive(params_.skin, "Verlet skin");
  check_positive(params_.contact.reference_speed, "reference impact speed");
  check_positive(params_.contact.tangential_stiffness_ratio, "tangential stiffness ratio");
  check_positive(params_.collision_speed, "collision speed for the time-step check");
  if (!(params_.contact.friction >= 0.0)) {
    fail("friction coefficient must be >= 0, got ", params_.contact.friction);
  }
  if (!(params_.drag >= 0.0)) fail("drag coefficient must be >= 0, got ", params_.drag);
  if (!(params_.max_initial_overlap >= 0.0)) {
    fail("initial overlap tolerance must be >= 0, got ", params_.max_initial_overlap);
  }
  if (!params_.gravity.allFinite()) fail("gravity must be finite");
  const Box& box = system_.box;
  check_positive(box.lx, "box length lx");
  check_positive(box.lz, "box length lz");
  const Spheres& s = system_.spheres;
  const std::size_t n = s.size();
  if (s.position.size() != n || s.velocity.size() != n || s.spin.size() != n ||
      s.mass.size() != n || s.inertia.size() != n || s.force.size() != n || s.torque.size() != n) {
    fail("sphere arrays have inconsistent lengths (", n, " radii)");
  }
  if (n > 0x3fffffff) fail("too many spheres: ", n);
  double r_max = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    if (!(s.radius[i] > 0.0) || !std::isfinite(s.radius[i])) {
      fail("sphere ", i, " has non-positive radius ", s.radius[i]);
    }
    if (!(s.mass[i] > 0.0) || !(s.inertia[i] > 0.0)) {
      fail("sphere ", i, " has non-positive mass or inertia (density must be positive)");
    }
    if (!s.position[i].allFinite() || !s.velocity[i].allFinite() || !s.spin[i].allFinite()) {
      fail("sphere ", i, " has a non-finite position, velocity or spin");
    }
    r_max = std::max(r_max, s.radius[i]);
  }
  const double need = 2.0 * (2.0 * r_max + params_.skin);
  if (box.lx < need || box.lz < need) {
    fail("periodic box ", box.lx, " x ", box.lz, " m is too small: each side must be at least ",
         need, " m (twice the largest diameter plus skin)");
  }
  const Piston& piston = system_.piston;
  if (piston.mode != PistonMode::kAbsent) {
    check_positive(piston.thickness, "piston thickness");
    check_positive(piston.density, "piston density");
    if (!std::isfinite(piston.y) || !std::isfinite(piston.velocity) ||
        !std::isfinite(piston.applied_force)) {
      fail("piston state must be finite");
    }
  }
}

void Simulation::check_initial_overlaps() const {
  const Spheres& s = system_.spheres;
  const double tol = params_.max_initial_overlap;
  const PairArrays& pairs = list_.pairs();
  for (std::size_t p = 0; p < pairs.size(); ++p) {
    const std::int32_t i = pairs.i[p], j = pairs.j[p];
    const double xi = s.radius[i] + s.radius[j] - pairs.separation(p, s.position).norm();
    const double r_min = std::min(s.radius[i], s.radius[j]);
    if (xi > tol * r_min) {
      fail("spheres ", i, " and ", j, " overlap by ", xi, " m (", 100.0 * xi / r_min,
           "% of the smaller radius; the tolerance is ", 100.0 * tol, "%)");
    }
  }
  const Piston& piston = system_.piston;
  for (std::size_t i = 0; i < s.size(); ++i) {
    const double xi_bottom = s.radius[i] - s.position[i].y();
    if (xi_bottom > tol * s.radius[i]) {
      fail("sphere ", i, " overlaps the bottom wall by ", xi_bottom, " m (tolerance ", 100.0 * tol,
           "% of its radius)");
    }
    if (piston.mode != PistonMode::kAbsent) {
      const double xi_top = s.position[i].y() + s.radius[i] - piston.y;
      if (xi_top > tol * s.radius[i]) {
        fail("sphere ", i, " overlaps the piston by ", xi_top, " m (tolerance ", 100.0 * tol,
             "% of its radius)");
      }
    }
  }
}

void Simulation::check_time_step() const {
  const Spheres& s = system_.spheres;
  if (s.size() == 0) return;
  double speed = params_.collision_speed;
  for (const Vec3& v : s.velocity) speed = std::max(speed, 2.0 * v.norm());
  if (system_.piston.mode != PistonMode::kAbsent) {
    speed = std::max(speed, std::abs(system_.piston.velocity));
  }
  // The shortest collision: t_c grows with m_eff^2 / r_eff, smallest for two
  // copies of the lightest, smallest sphere (m/2, r/2).
  double t_c = INFINITY;
  std::size_t which = 0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    const double t =
        hertz_contact_time(0.5 * s.mass[i], 0.5 * s.radius[i], params_.material, speed);
    if (t < t_c) {
      t_c = t;
      which = i;
    }
  }
  const double steps = t_c / params_.time_step;
  if (steps < params_.min_steps_per_collision) {
    fail("time step ", params_.time_step, " s resolves the Hertz collision of two spheres like ",
         which, " at ", speed, " m/s (t_c = ", t_c, " s) in only ", steps, " steps; at least ",
         params_.min_steps_per_collision,
         " are needed: use dt <= ", t_c / params_.min_steps_per_collision, " s");
  }
}

void Simulation::update_sphere_constants() {
  const Spheres& s = system_.spheres;
  const std::size_t n = s.size();
  inv_mass_.resize(3 * n);
  inv_inertia_.resize(3 * n);
  wall_kn_.resize(n);
  bottom_damping_base_.resize(n);
  piston_damping_base_.resize(n);
  const double piston_mass = system_.piston.mass(system_.box);
  for (std::size_t i = 0; i < n; ++i) {
    for (int d = 0; d < 3; ++d) {
      inv_mass_[3 * i + d] = 1.0 / s.mass[i];
      inv_inertia_[3 * i + d] = 1.0 / s.inertia[i];
    }
    // A flat wall: r_eff = r; the bottom has infinite mass (m_eff = m), the
    // piston its own mass.
    wall_kn_[i] = model_.normal_stiffness(s.radius[i]);
    bottom_damping_base_[i] = model_.damping_base(s.mass[i], wall_kn_[i]);
    piston_damping_base_[i] =
        model_.damping_base(effective_mass(s.mass[i], piston_mass), wall_kn_[i]);
  }
  update_weights();
  bottom_spring_.resize(n, Vec3::Zero());
  piston_spring_.resize(n, Vec3::Zero());
  bottom_force_.resize(n, Vec3::Zero());
  piston_force_.resize(n, Vec3::Zero());
  bottom_overlap_.resize(n, 0.0);
  piston_overlap_.resize(n, 0.0);
  for (std::vector<double>& push : piston_push_) push.resize(n, 0.0);
  near_wall_.resize(n, 0);
}

void Simulation::update_weights() {
  const Spheres& s = system_.spheres;
  weight_.resize(3 * s.size());
  for (std::size_t i = 0; i < s.size(); ++i) {
    for (int d = 0; d < 3; ++d) weight_[3 * i + d] = s.mass[i] * params_.gravity[d];
  }
}

// The thread count (0: the OpenMP default) and the per-thread state sized
// for it.
void Simulation::use_threads(int threads) {
  threads_ = resolve_threads(threads);
  work_.resize(threads_);
  for (TeamBarrier* barrier : team_barriers()) {
    barrier->resize(threads_);
  }
  moved_.resize(static_cast<std::size_t>(threads_));
  undo_.resize(static_cast<std::size_t>(threads_));
}

// ---------------------------------------------------------------------------
// Neighbours

void Simulation::rebuild() {
  Spheres& s = system_.spheres;
  const Box& box = system_.box;
  for (Vec3& x : s.position) {
    x.x() -= box.lx * std::floor(x.x() / box.lx);
    x.z() -= box.lz * std::floor(x.z() / box.lz);
  }
  reference_ = s.position;
  piston_reference_y_ = system_.piston.y;
  build_lists();
  update_near();
}

// The Verlet list around reference_, and what depends on it: the wall
// contact candidates and the pair ranges.
void Simulation::build_lists() {
  const Spheres& s = system_.spheres;
  list_.build(reference_, s.radius, s.mass, system_.box, params_.skin, model_);
  update_candidates();
  update_force_ranges();
}

// The margin g is set from how fast the spheres moved since the last near
// list: wide enough that at that speed no sphere moves g/2 within
// 2 kNearPeriod steps (so the period, not the motion, usually triggers the
// next one), never wider than the skin, never narrower than
// kMinNearGapFraction of it. With no motion measured yet: the skin.
void Simulation::update_near() {
  double gap = params_.skin;
  if (near_steps_ > 0) {
    const double per_step = std::sqrt(near_moved2_) / static_cast<double>(near_steps_);
    gap =
        std::clamp(4.0 * kNearPeriod * per_step, kMinNearGapFraction * params_.skin, params_.skin);
  }
  list_.update_near(system_.spheres.position, system_.spheres.radius, gap);
  near_steps_ = 0;
  near_moved2_ = 0.0;
}

void Simulation::update_candidates() {
  const Spheres& s = system_.spheres;
  const bool has_piston = system_.piston.mode != PistonMode::kAbsent;
  bottom_candidates_.clear();
  piston_candidates_.clear();
  const double skin = params_.skin;
  for (std::size_t i = 0; i < s.size(); ++i) {
    const double y = reference_[i].y(), r = s.radius[i];
    std::uint8_t flags = 0;
    if (y - r < skin) flags |= 1;
    if (has_piston && y + r > piston_reference_y_ - skin) flags |= 2;
    near_wall_[i] = flags;
    // A sphere far from a wall cannot touch it before the next build: its
    // wall contact history is cleared.
    auto sort = [&](bool near, std::vector<std::int32_t>& candidates, Vec3& spring, Vec3& force,
                    double& overlap) {
      if (near) {
        candidates.push_back(static_cast<std::int32_t>(i));
      } else {
        spring.setZero();
        force.setZero();
        overlap = 0.0;
      }
    };
    sort(flags & 1, bottom_candidates_, bottom_spring_[i], bottom_force_[i], bottom_overlap_[i]);
    sort(flags & 2, piston_candidates_, piston_spring_[i], piston_force_[i], piston_overlap_[i]);
  }
}

// ---------------------------------------------------------------------------
// Forces

namespace {

// One block of closed pair contacts in structure-of-arrays form, gathered
// from the pair and sphere arrays so that the contact law runs over
// contiguous lanes (pair_block_forces) and the results are scattered back
// afterwards.
constexpr std::size_t kBlock = 64;
struct PairBlock {
  // in: separation (i minus j), its square, the radii and their sum
  double dx[kBlock], dy[kBlock], dz[kBlock], d2[kBlock], sum_r[kBlock], ri[kBlock], rj[kBlock];
  // in: v_i - v_j, the spins, the pair constants (kn, A)
  double dvx[kBlock], dvy[kBlock], dvz[kBlock];
  double wix[kBlock], wiy[kBlock], wiz[kBlock], wjx[kBlock], wjy[kBlock], wjz[kBlock];
  double kn[kBlock], damping[kBlock];
  // in and out: the tangential spring
  double sx[kBlock], sy[kBlock], sz[kBlock];
  // out: force on i, n x f_t, half the overlap, the lever arms a_i, a_j
  double fx[kBlock], fy[kBlock], fz[kBlock], cx[kBlock], cy[kBlock], cz[kBlock], h[kBlock];
  double ai[kBlock], aj[kBlock];
};

// The SIMD passes' clones (see pair_block_body).
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__) && \
    !defined(__SANITIZE_ADDRESS__)
#define IMPACT_DEM_SIMD_CLONES __attribute__((target_clones("avx512f", "avx2", "default")))
#else
#define IMPACT_DEM_SIMD_CLONES
#endif

// Sphere `sphere`'s sums while the pair loop is in a run of pairs with the
// same i (none before the first pair).
struct RunningSums {
  static constexpr std::size_t kNone = static_cast<std::size_t>(-1);
  std::size_t sphere = kNone;
  SphereSums sums{};
  void store(SphereSums* all) const {
    if (sphere != kNone) all[sphere] = sums;
  }
};

// Adds a block's pair forces and torques into its range's sums, pair by
// pair: +f on i, -f on j; the torque -a (n x f_t) on both, a = r - xi/2.
// Sphere i's sums stay in registers (`run`) while the pairs have the same i
// (the pairs are sorted by i, so such runs are long) instead of being read
// and written back for every pair. Bitwise the same as adding into the
// array pair by pair: the additions to i's sums come in the same order,
// since no pair of the run has i as its j (j > i). The fourth lanes add
// zero. The torque's multiply and subtract stay two roundings only because
// the engine is compiled with -ffp-contract=off (see pair_block_body).
IMPACT_DEM_SIMD_CLONES
void add_block_sums(const PairBlock& b, std::size_t m, const std::size_t* which_i,
                    const std::size_t* which_j, std::size_t base, SphereSums* __restrict sums,
                    RunningSums& run) {
  RunningSums local = run;  // (a local copy stays in registers)
  for (std::size_t k = 0; k < m; ++k) {
    const std::size_t i = which_i[k] - base, j = which_j[k] - base;
    const Lanes4 f = {b.fx[k], b.fy[k], b.fz[k], 0.0};
    const Lanes4 c = {b.cx[k], b.cy[k], b.cz[k], 0.0};
    if (i != local.sphere) {
      local.store(sums);
      local.sums = sums[i];
      local.sphere = i;
    }
    local.sums.force += f;
    local.sums.torque -= b.ai[k] * c;
    sums[j].force -= f;
    sums[j].torque -= b.aj[k] * c;
  }
  run = local;
}

// Pair range r's pairs [first, end) of the Verlet list's n_pairs: the
// Verlet list's blocks of kBlock pairs shared out evenly in order.
struct PairSpan {
  std::size_t first, end;
};
PairSpan range_pairs(int r, std::size_t n_pairs) {
  const std::size_t n_blocks = (n_pairs + kBlock - 1) / kBlock;
  const auto at = [&](int k) {
    return std::min(n_pairs, n_blocks * static_cast<std::size_t>(k) / kForceRanges * kBlock);
  };
  return {at(r), at(r + 1)};
}

// The contact law over the m lanes of a block. The lanes are independent and
// contact_force is branch-free, so this loop is vectorised; it is compiled
// for AVX-512, AVX2 and baseline x86-64 and the loader picks the best the
// machine has (target_clones). The engine is compiled with
// -ffp-contract=off, so no clone contracts a * b + c into a fused
// multiply-add (the AVX-512 clone could: AVX-512F has its own), and every
// clone rounds exactly as the scalar code does: results do not depend on
// the machine's SIMD width.
template <bool kTsuji>
[[gnu::always_inline]] inline void pair_block_body(PairBlock& b, std::size_t m, double kt_ratio,
                                                   double mu, double spring_dt) {
#pragma omp simd
  for (std::size_t k = 0; k < m; ++k) {
    const double d = std::sqrt(b.d2[k]);
    const double inv_d = 1.0 / d;
    const double overlap = b.sum_r[k] - d;
    const double sqrt_xi = std::sqrt(overlap);
    const double nx = b.dx[k] * inv_d, ny = b.dy[k] * inv_d, nz = b.dz[k] * inv_d;
    const double h = 0.5 * overlap;
    // Contact point at a_i = r_i - xi/2 from i and a_j = r_j - xi/2 from j.
    const double ai = b.ri[k] - h, aj = b.rj[k] - h;
    const double wx = ai * b.wix[k] + aj * b.wjx[k];
    const double wy = ai * b.wiy[k] + aj * b.wjy[k];
    const double wz = ai * b.wiz[k] + aj * b.wjz[k];
    // v_rel = v_i - v_j - (a_i w_i + a_j w_j) x n
    const double vx = b.dvx[k] - (wy * nz - wz * ny);
    const double vy = b.dvy[k] - (wz * nx - wx * nz);
    const double vz = b.dvz[k] - (wx * ny - wy * nx);
    const ContactForce cf =
        contact_force<kTsuji>(nx, ny, nz, overlap, sqrt_xi, vx, vy, vz, b.kn[k], b.damping[k],
                              kt_ratio, mu, spring_dt, b.sx[k], b.sy[k], b.sz[k]);
    b.fx[k] = cf.fn * nx + cf.ftx;
    b.fy[k] = cf.fn * ny + cf.fty;
    b.fz[k] = cf.fn * nz + cf.ftz;
    // n x f_t: torque on i is -a_i (n x f_t), on j -a_j (n x f_t)
    b.cx[k] = ny * cf.ftz - nz * cf.fty;
    b.cy[k] = nz * cf.ftx - nx * cf.ftz;
    b.cz[k] = nx * cf.fty - ny * cf.ftx;
    b.ai[k] = ai;
    b.aj[k] = aj;
    b.h[k] = h;
  }
}

IMPACT_DEM_SIMD_CLONES
void pair_block_forces_hertz(PairBlock& b, std::size_t m, double kt_ratio, double mu,
                             double spring_dt) {
  pair_block_body<false>(b, m, kt_ratio, mu, spring_dt);
}

IMPACT_DEM_SIMD_CLONES
void pair_block_forces_tsuji(PairBlock& b, std::size_t m, double kt_ratio, double mu,
                             double spring_dt) {
  pair_block_body<true>(b, m, kt_ratio, mu, spring_dt);
}

}  // namespace

// Each pair range's window of spheres, from its first pair's i (the pairs
// are sorted by i) to its largest j, and its zeroed sums. Spheres stored in
// roughly spatial order (a bed made layer by layer) give windows little
// wider than the range's share of the spheres; any order is correct.
void Simulation::update_force_ranges() {
  const PairArrays& pairs = list_.pairs();
  const std::size_t n = system_.spheres.size();
  std::size_t offset = 0;
  for (int r = 0; r < kForceRanges; ++r) {
    const PairSpan span = range_pairs(r, pairs.size());
    ForceRange& range = ranges_[r];
    range = ForceRange{0, 0, offset};
    // It owns the spheres from its first pair's i to the next range's (the
    // last range: to the end; a range without pairs: none).
    range.own_begin =
        r == 0 ? 0
               : (span.first < pairs.size() ? static_cast<std::size_t>(pairs.i[span.first]) : n);
    if (r > 0) ranges_[r - 1].own_end = range.own_begin;
    if (span.first == span.end) continue;
    range.first_sphere = static_cast<std::size_t>(pairs.i[span.first]);
    range.end_sphere = range.first_sphere;
    for (std::size_t p = span.first; p < span.end; ++p) {
      range.end_sphere = std::max(range.end_sphere, static_cast<std::size_t>(pairs.j[p]) + 1);
    }
    offset += range.end_sphere - range.first_sphere;
  }
  ranges_[kForceRanges - 1].own_end = n;
  // The first range whose window reaches each range's own spheres (no later
  // range's does: their first spheres come after them).
  for (int r = 0; r < kForceRanges; ++r) {
    int q = 0;
    while (q < r && ranges_[q].end_sphere <= ranges_[r].own_begin) ++q;
    ranges_[r].first_reaching = static_cast<std::size_t>(q);
  }
  range_sums_.assign(offset, SphereSums{});
}

// The springs' buffers for a pair loop: with `current` < 0, the springs in
// place (and the other buffer, kept zero where not touching); else (advance
// on several threads) buffer `current` read and the other written.
Simulation::SpringBuffers Simulation::spring_buffers(int current) {
  PairArrays& pairs = list_.pairs();
  double* buffer[2] = {pairs.spring.data(), pairs.spring_next.data()};
  if (current < 0) return {buffer[0], buffer[0], buffer[1]};
  return {buffer[current], buffer[1 - current], buffer[1 - current]};
}

// The pair loop in `mode` on the springs of buffer `current` (the contact
// model's template chosen here).
void Simulation::pair_loop(double spring_dt, PairMode mode, int current) {
  const double scale = model_.damping_scale();
  const bool tsuji = model_.tsuji();
  const SpringBuffers springs = spring_buffers(current);
  switch (mode) {
    case PairMode::kPlain:
      tsuji ? pair_forces<true, PairMode::kPlain>(spring_dt, scale, springs)
            : pair_forces<false, PairMode::kPlain>(spring_dt, scale, springs);
      break;
    case PairMode::kRecord:
      tsuji ? pair_forces<true, PairMode::kRecord>(spring_dt, scale, springs)
            : pair_forces<false, PairMode::kRecord>(spring_dt, scale, springs);
      break;
    case PairMode::kSpeculative:
      tsuji ? pair_forces<true, PairMode::kSpeculative>(spring_dt, scale, springs)
            : pair_forces<false, PairMode::kSpeculative>(spring_dt, scale, springs);
      break;
  }
}

// The near list's pairs, run by every thread of the team (see in_parallel),
// ending with the thread's arrival at pair_done_ (no wait: sphere_forces
// waits for the threads before it, the only ones whose sums it needs). The
// Verlet list's blocks are split into kForceRanges fixed ranges, each with
// its own sums (left zero by the previous sphere_forces), so that no two
// threads add into one sum and each sum is taken in ascending pair order
// whatever thread runs the range. The ranges are shared among the threads
// by WorkSharing (work_sharing.hpp): each thread a contiguous run of them,
// sized from the threads' measured speeds; a thread whose run has moved
// first waits for every other's per-sphere pass (step_done_), since its
// new ranges read spheres another thread moved. kSpeculative logs the
// contacts it opens or closes (advance).
template <bool kTsuji, Simulation::PairMode kMode>
void Simulation::pair_forces(double spring_dt, double damping_scale, const SpringBuffers& springs) {
  SpringUndo* log = nullptr;
  ThreadUndo& undo = undo_[static_cast<std::size_t>(omp_get_thread_num())];
  if constexpr (kMode == PairMode::kSpeculative) {
    // (allocates only when the near list has outgrown every earlier one)
    if (undo.log.size() < list_.near().size()) undo.log.resize(list_.near().size());
    log = undo.log.data();
  }
  std::size_t logged = 0;
  work_.for_each(
      kForceRanges,
      [&](std::size_t r) {
        pair_range_forces<kTsuji, kMode>(r, spring_dt, damping_scale, springs, log, logged);
      },
      [&] { step_done_.wait_for_others(); });
  undo.used = logged;
  pair_done_.arrive();
}

// Undoes the calling thread's last pair loop, a speculative one on buffer
// `current` (advance): the contacts it opened or closed from the undo log,
// and its ranges' sums zeroed. What it wrote in the other buffer stays,
// except where a contact it closed is open again (zero, as for every pair
// not touching). (The pair results of contacts it found opened stay zeroed;
// the loop that replaces it zeroes them again, and nothing reads them in
// between.)
void Simulation::undo_speculation(int current) {
  PairArrays& pairs = list_.pairs();
  const SpringBuffers springs = spring_buffers(current);
  double* in = springs.in;
  ThreadUndo& undo = undo_[static_cast<std::size_t>(omp_get_thread_num())];
  for (std::size_t k = 0; k < undo.used; ++k) {
    const SpringUndo& entry = undo.log[k];
    const auto p = static_cast<std::size_t>(entry.pair);
    std::copy(entry.spring, entry.spring + 3, in + 3 * p);
    if (!entry.touching) std::fill_n(springs.out + 3 * p, 3, 0.0);
    pairs.touching[p] = entry.touching;
  }
  undo.used = 0;
  const WorkSharing::Segment own = work_.repeat_segment(kForceRanges);
  for (std::size_t r = own.front; r < own.back; ++r) {
    const ForceRange& range = ranges_[r];
    std::fill_n(range_sums_.begin() + range.offset, range.end_sphere - range.first_sphere,
                SphereSums{});
  }
}

// Pair range r of pair_forces, in blocks of kBlock pairs: distances and the
// open/closed test; a gather of the closed ones into a PairBlock; the
// contact law over the block's lanes; a scatter of the springs (and
// results); the sums of each pair's force and torques into its two
// spheres' sums in the range's window (add_block_sums). The array
// pointers are hoisted into restrict-qualified locals (not captured by a
// lambda, which costs them their restrict) so that each pass is one
// straight inline loop.
template <bool kTsuji, Simulation::PairMode kMode>
void Simulation::pair_range_forces(std::size_t r, double spring_dt, double damping_scale,
                                   const SpringBuffers& buffers, SpringUndo* log,
                                   std::size_t& logged) {
  constexpr bool kRecord = kMode == PairMode::kRecord;
  constexpr bool kLog = kMode == PairMode::kSpeculative;
  PairArrays& pairs = list_.pairs();
  const Spheres& s = system_.spheres;
  const std::size_t n_pairs = pairs.size();
  const std::int32_t* __restrict pi = pairs.i.data();
  const std::int32_t* __restrict pj = pairs.j.data();
  const double* __restrict shift_x = pairs.shift_x.data();
  const double* __restrict shift_z = pairs.shift_z.data();
  const double* __restrict kn = pairs.kn.data();
  const double* __restrict damping_base = pairs.damping_base.data();
  // (in and out are the same array when in place: not restrict)
  double* spring_in = buffers.in;
  double* spring_out = buffers.out;
  double* spring_other = buffers.other;
  PairResult* __restrict results = pairs.result.data();
  std::uint8_t* __restrict touching = pairs.touching.data();
  const double* __restrict x = s.position.data()->data();
  const double* __restrict v = s.velocity.data()->data();
  const double* __restrict w = s.spin.data()->data();
  const double* __restrict radius = s.radius.data();
  const double kt_ratio = params_.contact.tangential_stiffness_ratio;
  const double mu = params_.contact.friction;
  const std::vector<std::int32_t>& near = list_.near();
  // Zero on entry: sphere_forces clears each sum as it reads it. Sphere
  // k's sums are at k - base of these.
  const ForceRange& range = ranges_[r];
  SphereSums* sums = range_sums_.data() + range.offset;
  const std::size_t base = range.first_sphere;
  // The range's pairs of the Verlet list, of which those on the near list
  // (the others are certainly open).
  const PairSpan span = range_pairs(static_cast<int>(r), n_pairs);
  const auto near_index = [&](std::size_t p) {
    return static_cast<std::size_t>(
        std::lower_bound(near.begin(), near.end(), static_cast<std::int32_t>(p)) - near.begin());
  };
  const std::size_t first = near_index(span.first), last = near_index(span.end);
  const std::int32_t* __restrict near_pairs = near.data();
  RunningSums run;
  for (std::size_t begin = first; begin < last; begin += kBlock) {
    const std::size_t end = std::min(last, begin + kBlock);
    // the closed pairs' indices: pair, sphere i, sphere j
    std::size_t which[kBlock], which_i[kBlock], which_j[kBlock];
    PairBlock b;
    std::size_t m = 0;
    for (std::size_t q = begin; q < end; ++q) {
      const auto p = static_cast<std::size_t>(near_pairs[q]);
      const std::size_t i = static_cast<std::size_t>(pi[p]), j = static_cast<std::size_t>(pj[p]);
      const double dx = x[3 * i] - x[3 * j] + shift_x[p];
      const double dy = x[3 * i + 1] - x[3 * j + 1];
      const double dz = x[3 * i + 2] - x[3 * j + 2] + shift_z[p];
      const double sum_r = radius[i] + radius[j];
      const double d2 = dx * dx + dy * dy + dz * dz;
      if (d2 >= sum_r * sum_r) {
        if (touching[p]) {  // the contact just opened: forget it, in both buffers
          double* spring = spring_in + 3 * p;
          if constexpr (kLog) {
            log[logged++] =
                SpringUndo{{spring[0], spring[1], spring[2]}, static_cast<std::int32_t>(p), 1};
          }
          touching[p] = 0;
          results[p] = PairResult{};
          std::fill_n(spring, 3, 0.0);
          std::fill_n(spring_other + 3 * p, 3, 0.0);
        }
        continue;
      }
      which[m] = p;
      which_i[m] = i;
      which_j[m] = j;
      b.dx[m] = dx;
      b.dy[m] = dy;
      b.dz[m] = dz;
      b.d2[m] = d2;
      b.sum_r[m] = sum_r;
      ++m;
    }
    for (std::size_t k = 0; k < m; ++k) {
      const std::size_t p = which[k], i = which_i[k], j = which_j[k];
      b.ri[k] = radius[i];
      b.rj[k] = radius[j];
      b.dvx[k] = v[3 * i] - v[3 * j];
      b.dvy[k] = v[3 * i + 1] - v[3 * j + 1];
      b.dvz[k] = v[3 * i + 2] - v[3 * j + 2];
      b.wix[k] = w[3 * i];
      b.wiy[k] = w[3 * i + 1];
      b.wiz[k] = w[3 * i + 2];
      b.wjx[k] = w[3 * j];
      b.wjy[k] = w[3 * j + 1];
      b.wjz[k] = w[3 * j + 2];
      b.kn[k] = kn[p];
      b.damping[k] = damping_scale * damping_base[p];
      b.sx[k] = spring_in[3 * p];
      b.sy[k] = spring_in[3 * p + 1];
      b.sz[k] = spring_in[3 * p + 2];
      if constexpr (kLog) {  // a new contact (its spring is zero)
        if (!touching[p])
          log[logged++] = SpringUndo{{0.0, 0.0, 0.0}, static_cast<std::int32_t>(p), 0};
      }
    }
    if (kTsuji) {
      pair_block_forces_tsuji(b, m, kt_ratio, mu, spring_dt);
    } else {
      pair_block_forces_hertz(b, m, kt_ratio, mu, spring_dt);
    }
    for (std::size_t k = 0; k < m; ++k) {
      const std::size_t p = which[k];
      spring_out[3 * p] = b.sx[k];
      spring_out[3 * p + 1] = b.sy[k];
      spring_out[3 * p + 2] = b.sz[k];
      touching[p] = 1;
      if (kRecord) {
        PairResult& out = results[p];
        out.force[0] = b.fx[k];
        out.force[1] = b.fy[k];
        out.force[2] = b.fz[k];
        out.cross[0] = b.cx[k];
        out.cross[1] = b.cy[k];
        out.cross[2] = b.cz[k];
        out.half_overlap = b.h[k];
      }
    }
    add_block_sums(b, m, which_i, which_j, base, sums, run);
  }
  run.store(sums);
}

namespace {

// A sphere against a horizontal plane at height `plane` whose normal towards
// the sphere is (0, side, 0) and which moves vertically at `plane_velocity`.
// Returns the overlap (<= 0: no contact; spring and force are then reset).
template <bool kTsuji>
double wall_contact(const Vec3& x, const Vec3& v, const Vec3& w, double r, double plane,
                    double side, double plane_velocity, double kn, double damping,
                    const ContactParams& cp, double spring_dt, Vec3& spring, Vec3& force,
                    Vec3& torque) {
  const double dist = side * (x.y() - plane);
  const double overlap = r - dist;
  if (overlap <= 0.0) {
    spring.setZero();
    force.setZero();
    return 0.0;
  }
  // Contact point on the plane, a = dist from the centre along -n.
  // v_rel = v - a w x n - v_wall, with w x (0, s, 0) = (-s w_z, 0, s w_x).
  const double a = dist;
  const double vx = v.x() + a * side * w.z();
  const double vy = v.y() - plane_velocity;
  const double vz = v.z() - a * side * w.x();
  const ContactForce cf = contact_force<kTsuji>(
      0.0, side, 0.0, overlap, std::sqrt(overlap), vx, vy, vz, kn, damping,
      cp.tangential_stiffness_ratio, cp.friction, spring_dt, spring.x(), spring.y(), spring.z());
  force = Vec3(cf.ftx, cf.fn * side + cf.fty, cf.ftz);
  // torque = -a n x f_t, n x f_t = (s f_tz, 0, -s f_tx)
  torque.x() -= a * side * cf.ftz;
  torque.z() += a * side * cf.ftx;
  return overlap;
}

}  // namespace

// Contacts of sphere i with the bottom wall and the piston (it is near one).
template <bool kTsuji>
void Simulation::wall_forces(std::size_t i, double spring_dt, double damping_scale,
                             const Piston& piston, Vec3& force, Vec3& torque) {
  const Spheres& s = system_.spheres;
  const ContactParams& cp = params_.contact;
  const std::uint8_t near = near_wall_[i];
  if (near & 1) {
    bottom_overlap_[i] =
        wall_contact<kTsuji>(s.position[i], s.velocity[i], s.spin[i], s.radius[i], 0.0, 1.0, 0.0,
                             wall_kn_[i], damping_scale * bottom_damping_base_[i], cp, spring_dt,
                             bottom_spring_[i], bottom_force_[i], torque);
    force += bottom_force_[i];
  }
  if (near & 2) {
    piston_overlap_[i] =
        wall_contact<kTsuji>(s.position[i], s.velocity[i], s.spin[i], s.radius[i], piston.y, -1.0,
                             piston.velocity, wall_kn_[i], damping_scale * piston_damping_base_[i],
                             cp, spring_dt, piston_spring_[i], piston_force_[i], torque);
    force += piston_force_[i];
  }
}

namespace {

// The per-sphere passes run over blocks of kSphereBlock spheres, each pass a
// straight loop over the block's 3 kSphereBlock components, compiled like
// the pair kernel (vectorised, no FMA contraction, same rounding in every
// clone).
constexpr std::size_t kSphereBlock = 64;

// First half kick and drift of n components.
IMPACT_DEM_SIMD_CLONES
void kick_and_drift(std::size_t n, double* x, double* v, double* w, const double* force,
                    const double* torque, const double* inv_mass, const double* inv_inertia,
                    double half_dt, double dt) {
  half_kick(n, v, w, force, torque, inv_mass, inv_inertia, half_dt);
  drift(n, x, v, dt);
}

// The largest squared distances of n spheres' positions x (3 per sphere)
// from `reference` and from `near_reference`, taken into verlet2 and near2
// (a maximum is exact in any order, so the lanes may take it apart).
IMPACT_DEM_SIMD_CLONES
void max_displacements(std::size_t n, const double* __restrict x,
                       const double* __restrict reference, const double* __restrict near_reference,
                       double& verlet2, double& near2) {
  double far = verlet2, near = near2;
#pragma omp simd reduction(max : far, near)
  for (std::size_t i = 0; i < n; ++i) {
    const double dx = x[3 * i] - reference[3 * i], dy = x[3 * i + 1] - reference[3 * i + 1],
                 dz = x[3 * i + 2] - reference[3 * i + 2];
    far = std::max(far, dx * dx + dy * dy + dz * dz);
    const double nx = x[3 * i] - near_reference[3 * i],
                 ny = x[3 * i + 1] - near_reference[3 * i + 1],
                 nz = x[3 * i + 2] - near_reference[3 * i + 2];
    near = std::max(near, nx * nx + ny * ny + nz * nz);
  }
  verlet2 = far;
  near2 = near;
}

// Adds one range's pair-force and torque sums over n spheres into force and
// torque (3 per sphere), and clears them for the next pair loop.
IMPACT_DEM_SIMD_CLONES
void add_range_sums(std::size_t n, double* __restrict force, double* __restrict torque,
                    SphereSums* __restrict sums) {
  // (a vector type's lanes may be read through its element type)
  const double* lanes = reinterpret_cast<const double*>(sums);
  for (std::size_t k = 0; k < n; ++k) {
    for (int c = 0; c < 3; ++c) {
      force[3 * k + c] += lanes[8 * k + c];
      torque[3 * k + c] += lanes[8 * k + 4 + c];
    }
  }
  std::fill_n(sums, n, SphereSums{});
}

// Body forces, gravity m g (`weight`) and the Stokes-like drag -c v, then
// (if `kick`) the second half kick.
IMPACT_DEM_SIMD_CLONES
void body_forces_and_kick(std::size_t n, double* __restrict force, const double* torque,
                          const double* weight, double drag, double* v, double* w,
                          const double* inv_mass, const double* inv_inertia, double half_dt,
                          bool kick) {
  for (std::size_t k = 0; k < n; ++k) force[k] += weight[k] - drag * v[k];
  if (kick) half_kick(n, v, w, force, torque, inv_mass, inv_inertia, half_dt);
}

}  // namespace

// All spheres, range by range (each thread takes the spheres of the pair
// ranges it took in the pair loop, so that the spheres stay in its core's
// cache) and block by block: each sphere's pair-force sums of the ranges
// whose windows hold it, added in range order (a range that does not touch
// a sphere would add zero), its wall contacts, body forces, and the second
// kick. With `next`, the block then goes on into the next step's first half
// kick and drift (first_half_step) while its data is in cache: the same
// operations in the same order as in a pass of their own; their largest
// displacements are taken into *next. With `piston_push`, the y components
// of the piston contacts' forces are also written there.
void Simulation::sphere_forces(double spring_dt, double damping_scale, const Piston& piston,
                               bool kick, Displacement* next, double* piston_push) {
  Spheres& s = system_.spheres;
  const std::uint8_t* __restrict near_wall = near_wall_.data();
  double* v = s.velocity.data()->data();
  double* w = s.spin.data()->data();
  double* force = s.force.data()->data();
  double* torque = s.torque.data()->data();
  const bool tsuji = model_.tsuji();
  const double drag = params_.drag;
  const double half_dt = 0.5 * params_.time_step;
  if (next) *next = Displacement{};
  const auto block = [&](std::size_t r, std::size_t begin, std::size_t end) {
    const std::size_t k = 3 * begin, m = 3 * (end - begin);
    std::fill(force + k, force + k + m, 0.0);
    std::fill(torque + k, torque + k + m, 0.0);
    for (std::size_t q = ranges_[r].first_reaching; q <= r; ++q) {
      const ForceRange& range = ranges_[q];
      const std::size_t a = std::max(begin, range.first_sphere);
      const std::size_t b = std::min(end, range.end_sphere);
      if (a >= b) continue;
      add_range_sums(b - a, force + 3 * a, torque + 3 * a,
                     range_sums_.data() + range.offset + (a - range.first_sphere));
    }
    for (std::size_t i = begin; i < end; ++i) {
      if (!near_wall[i]) continue;
      if (tsuji) {
        wall_forces<true>(i, spring_dt, damping_scale, piston, s.force[i], s.torque[i]);
      } else {
        wall_forces<false>(i, spring_dt, damping_scale, piston, s.force[i], s.torque[i]);
      }
      if (piston_push && (near_wall[i] & 2)) piston_push[i] = piston_force_[i].y();
    }
    body_forces_and_kick(m, force + k, torque + k, weight_.data() + k, drag, v + k, w + k,
                         inv_mass_.data() + k, inv_inertia_.data() + k, half_dt, kick);
    if (next) first_half_step(begin, end, *next);
  };
  // The spheres that no earlier thread's pair ranges reach, until those
  // threads' pair loops are done; then the others (`reached`), which those
  // threads' next pair loops wait for (boundary_done_); then the rest.
  const std::size_t reached = spheres_reached_by_earlier_threads();
  const WorkSharing::Segment own = work_.repeat_segment(kForceRanges);
  bool boundary_done = false;
  const auto polled = [&](std::size_t r, std::size_t begin, std::size_t end) {
    if (!boundary_done && pair_done_.earlier_arrived()) {
      // (inside the repeat below, so timed with it)
      for (std::size_t q = own.front; q < own.back; ++q) range_sphere_blocks(q, block, 0, reached);
      boundary_done_.arrive();
      boundary_done = true;
    }
    block(r, begin, end);
  };
  for_each_sphere_block(polled, reached, system_.spheres.size());
  if (!boundary_done) {
    pair_done_.wait_for_earlier();
    for_each_sphere_block(block, 0, reached);
    boundary_done_.arrive();
  }
}

// The end of the windows of the pair ranges of the threads before the
// calling one in the per-sphere pass (0 for the first thread): the spheres
// before it may need their sums.
std::size_t Simulation::spheres_reached_by_earlier_threads() {
  const std::size_t front = work_.repeat_segment(kForceRanges).front;
  std::size_t reached = 0;
  for (std::size_t q = 0; q < front; ++q) reached = std::max(reached, ranges_[q].end_sphere);
  return reached;
}

// The first half kick and drift of spheres [begin, end), and their largest
// squared displacements from the Verlet list's and the near list's
// positions.
void Simulation::first_half_step(std::size_t begin, std::size_t end, Displacement& moved) {
  Spheres& s = system_.spheres;
  const std::size_t k0 = 3 * begin, m = 3 * (end - begin);
  double* x = s.position.data()->data();
  kick_and_drift(m, x + k0, s.velocity.data()->data() + k0, s.spin.data()->data() + k0,
                 s.force.data()->data() + k0, s.torque.data()->data() + k0, inv_mass_.data() + k0,
                 inv_inertia_.data() + k0, 0.5 * params_.time_step, params_.time_step);
  max_displacements(end - begin, x + k0, reference_.data()->data() + k0,
                    list_.near_reference().data()->data() + k0, moved.verlet2, moved.near2);
}

// Runs block(r, begin, end) over blocks [begin, end) of at most
// kSphereBlock of the spheres each pair range r owns (those in [from, to)
// only), with the ranges shared among the threads as in the last pair loop.
template <class Block>
void Simulation::for_each_sphere_block(Block&& block, std::size_t from, std::size_t to) {
  work_.repeat(kForceRanges, [&](std::size_t r) { range_sphere_blocks(r, block, from, to); });
}

// block(r, begin, end) over the blocks of pair range r's spheres in [from, to).
template <class Block>
void Simulation::range_sphere_blocks(std::size_t r, Block& block, std::size_t from,
                                     std::size_t to) {
  const ForceRange& range = ranges_[r];
  const std::size_t end = std::min(range.own_end, to);
  for (std::size_t begin = std::max(range.own_begin, from); begin < end; begin += kSphereBlock) {
    block(r, begin, std::min(end, begin + kSphereBlock));
  }
}

// The piston's force (its contacts summed in piston_contact_force's order,
// from piston_force_ or, if given, from the y components in piston_push)
// and, if `kick` and it is free, its second half kick.
void Simulation::piston_forces_and_kick(Piston& piston, bool kick,
                                        const double* piston_push) const {
  if (piston.mode == PistonMode::kAbsent) {
    piston.force = 0.0;
    return;
  }
  double contact = 0.0;
  if (piston_push) {
    for (const std::int32_t i : piston_candidates_) contact -= piston_push[i];
  } else {
    contact = piston_contact_force().y();
  }
  const double mass = piston.mass(system_.box);
  piston.force = piston.applied_force + mass * params_.gravity.y() + contact;
  if (kick && piston.mode == PistonMode::kFree) {
    piston.velocity += 0.5 * params_.time_step * piston.force / mass;
  }
}

// Runs `body` (whose WorkSharing loops, barriers and single directives bind
// to the innermost region) in one parallel region of threads_ threads, with
// the team barriers' counts zeroed before it (no thread waits then, and the
// fork orders the stores before the team's loads), or directly for one
// thread: an OpenMP region with if(false) still costs a runtime call and a
// team. Inside someone else's parallel region a region of its own is needed
// even for one thread, or the directives would bind to the caller's team.
template <class Body>
void Simulation::in_parallel(Body&& body) {
  if (threads_ > 1 || omp_in_parallel()) {
    for (TeamBarrier* barrier : team_barriers()) {
      barrier->reset();
    }
#pragma omp parallel num_threads(threads_)
    body();
  } else {
    body();
  }
}

// The force loops outside the step loop, run by every thread of the team,
// with the springs updated in place and the pair results written; then the
// piston's force.
void Simulation::evaluate_forces(double spring_dt, bool kick) {
  in_parallel([&] {
    pair_loop(spring_dt, PairMode::kRecord, -1);
    sphere_forces(spring_dt, model_.damping_scale(), system_.piston, kick, nullptr, nullptr);
  });
  piston_forces_and_kick(system_.piston, kick, nullptr);
}

// ---------------------------------------------------------------------------
// Stepping

void Simulation::step() {
  advance(1);
  notify_observers();
}

void Simulation::run(std::int64_t steps) {
  // Runs of steps up to the next step an observer sees, each in one
  // parallel region.
  for (std::int64_t done = 0; done < steps;) {
    std::int64_t count = 1;
    while (done + count < steps && !observer_due(system_.step + count)) ++count;
    advance(count);
    done += count;
    notify_observers();
  }
}

bool Simulation::observer_due(std::int64_t step) const {
  for (const ObserverEntry& entry : observers_) {
    if (step % entry.every == 0) return true;
  }
  return false;
}

void Simulation::notify_observers() {
  for (ObserverEntry& entry : observers_) {
    if (system_.step % entry.every == 0) entry.observer(*this);
  }
}

// `count` steps in one parallel region (see in_parallel). Each thread runs
// the first step's first half kick and drift of its spheres, then per step:
// the serial start of the step (the end of the one before: the piston's
// force and second half kick; then its first half and drift, the threads'
// largest displacements combined and the list checks), the pair loop, and
// the per-sphere pass fused with the next step's first half. Every thread
// runs the serial start on its own copy of the state it changes (StepState)
// from the same data in the same order, so that all copies stay equal; only
// a list update, when due, is made by one thread, between two barriers. The
// pair results (the only readers of which are the diagnostics, the
// observers and the checkpoint) are written on the last step only.
//
// The threads never all meet in a step without a list update. A thread
// waits for another only where it needs that one's results:
//   - its pair loop, for the later threads' spheres that its pair ranges
//     reach to have moved (boundary_done_, sent early in their per-sphere
//     passes), or for every other thread's per-sphere pass if its ranges
//     have moved (pair_forces);
//   - its per-sphere pass, for the earlier threads' pair loops, before the
//     spheres whose sums they hold (sphere_forces);
//   - its serial start, for every other thread's per-sphere pass of the step
//     before (step_done_), whose displacements and piston forces it reads.
//     Those are kept in two slots (moved_, piston_push_), one read while the
//     next is written, so that no thread waits for the others to have read.
// So that a thread need not wait for the others' last spheres to move before
// its pair loop, it runs the loop speculatively (may_speculate) before the
// list check that decides which list the loop must use, with an undo log of
// what it changes; when the check then finds a list update due, every
// thread undoes its loop (undo_speculation), the update is made, and the
// loop runs again. The check is the same on every thread and the loop that
// counts always runs on the list a serial run would use, so trajectories
// are bitwise the same for any number of threads.
void Simulation::advance(std::int64_t count) {
  if (count <= 0) return;
  if (forces_stale_) {
    // Forces at the current state without advancing the springs (as LAMMPS's
    // setup does), so that the first half kick has a force to use.
    evaluate_forces(0.0, false);
    forces_stale_ = false;
  }
  StepState final_state{system_.piston, near_steps_, near_moved2_};
  int last_buffer = -1;
  in_parallel([&] {
    StepState state = final_state;
    ThreadDisplacement& mine = moved_[static_cast<std::size_t>(omp_get_thread_num())];
    Displacement moved;
    for_each_sphere_block([&](std::size_t, std::size_t begin,
                              std::size_t end) { first_half_step(begin, end, moved); },
                          0, system_.spheres.size());
    mine.moved[0] = moved;
    boundary_done_.arrive();
    step_done_.arrive();
    const double dt = params_.time_step;
    // The springs' buffer (spring_buffers): on several threads, the pair loop
    // reads one and writes the other, so that a speculative loop can be
    // undone.
    int current = omp_get_num_threads() > 1 ? 0 : -1;
    for (std::int64_t k = 0; k < count; ++k) {
      const bool last = k + 1 == count;
      const int slot = static_cast<int>(k % 2);  // this step's; 1 - slot: the next one's
      const bool speculate = may_speculate(state, last);
      if (speculate) {
        // (the first step: as the previous run left the threads' ranges)
        k == 0 ? step_done_.wait_for_others() : boundary_done_.wait_for_later();
        pair_loop(dt, PairMode::kSpeculative, current);
      }
      step_done_.wait_for_others();  // every sphere has moved
      if (k > 0) piston_forces_and_kick(state.piston, true, piston_push_[slot].data());
      const ListUpdate update = start_step(state, combined_displacement(slot));
      if (update != ListUpdate::kNone) {
        if (speculate) {
          undo_speculation(current);
          if (omp_get_thread_num() == 0) ++undone_pair_loops_;
        }
        barrier_.wait();  // every thread has read what the update changes
#pragma omp single
        {
          commit(state);
          if (current == 1) list_.pairs().spring.swap(list_.pairs().spring_next);
          update == ListUpdate::kRebuild ? rebuild() : update_near();
        }
        if (current == 1) current = 0;
        state.near_steps = near_steps_;
        state.near_moved2 = near_moved2_;
      }
      if (!speculate || update != ListUpdate::kNone) {
        pair_loop(dt, last ? PairMode::kRecord : PairMode::kPlain, current);
      }
      if (current >= 0) current = 1 - current;
      sphere_forces(dt, model_.damping_scale(), state.piston, true, last ? nullptr : &moved,
                    piston_push_[1 - slot].data());
      if (!last) mine.moved[1 - slot] = moved;
      step_done_.arrive();
    }
    // (every thread's copy is the same)
    if (omp_get_thread_num() == 0) {
      final_state = state;
      last_buffer = current;
    }
  });
  // (after the region: a thread may be starting its last pair loop when
  // another has finished)
  commit(final_state);
  if (last_buffer == 1) list_.pairs().spring.swap(list_.pairs().spring_next);
  for (std::int64_t k = 1; k < count; ++k) advance_clock();
  finish_step();
}

// Whether a step's pair loop may run before its list check (advance): in a
// team of more than one thread, where the check can find no update due
// (then the speculative loop is the one that counts), except where the
// near list's period makes one certain, and on the last step, whose loop
// writes the pair results.
bool Simulation::may_speculate(const StepState& state, bool last) const {
  return omp_get_num_threads() > 1 && !last && state.near_steps + 1 < kNearPeriod;
}

// The largest of the team's threads' displacements in `slot` (exact in any
// order).
Simulation::Displacement Simulation::combined_displacement(int slot) const {
  Displacement moved;
  for (int t = 0; t < omp_get_num_threads(); ++t) {
    const Displacement& theirs = moved_[static_cast<std::size_t>(t)].moved[slot];
    moved.verlet2 = std::max(moved.verlet2, theirs.verlet2);
    moved.near2 = std::max(moved.near2, theirs.near2);
  }
  return moved;
}

// The serial part of a step after the spheres' first half kick and drift,
// which moved them `moved`, on `state`: the piston's half kick and drift,
// and which list update is due: the Verlet list rebuilt if a sphere or the
// piston has moved half the skin, or else the near list (margin g) remade
// every kNearPeriod steps, and a little before a sphere has moved g/2, so
// that rounding cannot let a pair off it touch. Every thread of advance()
// must come to the same decision (it does: the same operations on the same
// values), or the threads would take different barriers and hang.
Simulation::ListUpdate Simulation::start_step(StepState& state, const Displacement& moved) const {
  Piston& piston = state.piston;
  const double dt = params_.time_step;
  if (piston.mode == PistonMode::kFree) {
    piston.velocity += 0.5 * dt * piston.force / piston.mass(system_.box);
  }
  if (piston.mode != PistonMode::kAbsent) piston.y += dt * piston.velocity;
  const double half_skin = 0.5 * params_.skin;
  ++state.near_steps;
  state.near_moved2 = moved.near2;
  const double near_limit = (1.0 - 1e-6) * 0.5 * list_.near_gap();
  if (moved.verlet2 > half_skin * half_skin ||
      std::abs(piston.y - piston_reference_y_) > half_skin) {
    return ListUpdate::kRebuild;
  }
  if (moved.near2 > near_limit * near_limit || state.near_steps >= kNearPeriod) {
    return ListUpdate::kNear;
  }
  return ListUpdate::kNone;
}

// The step state of one thread's copy made the simulation's.
void Simulation::commit(const StepState& state) {
  system_.piston = state.piston;
  near_steps_ = state.near_steps;
  near_moved2_ = state.near_moved2;
}

// The serial end of a step, after its force loops: the piston's force and
// second half kick, the clock.
void Simulation::finish_step() {
  piston_forces_and_kick(system_.piston, true, nullptr);
  advance_clock();
}

void Simulation::advance_clock() {
  system_.time += params_.time_step;
  ++system_.step;
}

void Simulation::add_observer(std::int64_t every, Observer observer) {
  if (every <= 0) fail("observer interval must be positive, got ", every);
  observers_.push_back({every, std::move(observer)});
}

// ---------------------------------------------------------------------------
// Diagnostics

std::vector<Contact> Simulation::contacts() const {
  std::vector<Contact> out;
  visit_contacts([&](const Contact& c) { out.push_back(c); });
  return out;
}

Vec3 Simulation::bottom_wall_force() const {
  Vec3 total = Vec3::Zero();
  for (const std::int32_t i : bottom_candidates_) total -= bottom_force_[i];
  return total;
}

Vec3 Simulation::piston_contact_force() const {
  Vec3 total = Vec3::Zero();
  for (const std::int32_t i : piston_candidates_) total -= piston_force_[i];
  return total;
}

KineticEnergy Simulation::kinetic_energy() const {
  const Spheres& s = system_.spheres;
  KineticEnergy ke;
  for (std::size_t i = 0; i < s.size(); ++i) {
    ke.translational += 0.5 * s.mass[i] * s.velocity[i].squaredNorm();
    ke.rotational += 0.5 * s.inertia[i] * s.spin[i].squaredNorm();
  }
  return ke;
}

double Simulation::piston_kinetic_energy() const {
  const Piston& piston = system_.piston;
  if (piston.mode == PistonMode::kAbsent) return 0.0;
  return 0.5 * piston.mass(system_.box) * piston.velocity * piston.velocity;
}

double Simulation::max_relative_overlap() const {
  double worst = 0.0;
  const auto& r = system_.spheres.radius;
  visit_contacts([&](const Contact& c) {
    const double r_min = c.j >= 0 ? std::min(r[c.i], r[c.j]) : r[c.i];
    worst = std::max(worst, c.overlap / r_min);
  });
  return worst;
}

// ---------------------------------------------------------------------------
// Controls

void Simulation::set_gravity(const Vec3& g) {
  if (!g.allFinite()) fail("gravity must be finite");
  params_.gravity = g;
  update_weights();
  forces_stale_ = true;
}

void Simulation::set_drag(double c) {
  if (!(c >= 0.0)) fail("drag coefficient must be >= 0, got ", c);
  params_.drag = c;
  forces_stale_ = true;
}

void Simulation::set_restitution(double e) {
  ContactParams cp = params_.contact;
  cp.restitution = e;
  model_ = ContactModel(params_.material, cp);  // throws InputError for e outside (0, 1]
  params_.contact = cp;
  forces_stale_ = true;
}

void Simulation::set_time_step(double dt) {
  const double old = params_.time_step;
  params_.time_step = dt;
  try {
    check_positive(dt, "time step");
    check_time_step();
  } catch (...) {
    params_.time_step = old;
    throw;
  }
}

void Simulation::set_collision_check(double collision_speed, double min_steps) {
  check_positive(collision_speed, "collision speed for the time-step check");
  check_positive(min_steps, "minimum steps per collision");
  const SimulationParams old = params_;
  params_.collision_speed = collision_speed;
  params_.min_steps_per_collision = min_steps;
  try {
    check_time_step();
  } catch (...) {
    params_ = old;
    throw;
  }
}

void Simulation::set_friction(double mu) {
  if (!(mu >= 0.0) || !std::isfinite(mu)) fail("friction coefficient must be >= 0, got ", mu);
  params_.contact.friction = mu;
  forces_stale_ = true;
}

void Simulation::set_piston_slab(double thickness, double density) {
  check_positive(thickness, "piston thickness");
  check_positive(density, "piston density");
  system_.piston.thickness = thickness;
  system_.piston.density = density;
  update_sphere_constants();  // the piston's m_eff in its dashpots
  forces_stale_ = true;
}

void Simulation::set_skin(double skin) {
  check_positive(skin, "Verlet skin");
  const double old = params_.skin;
  params_.skin = skin;
  try {
    validate_system();
  } catch (...) {
    params_.skin = old;
    throw;
  }
  rebuild();
  forces_stale_ = true;  // the new list's ranges sum the forces in another order
}

void Simulation::set_threads(int threads) {
  use_threads(threads);
  params_.threads = threads;
}

void Simulation::place_piston(double y) {
  Piston& piston = system_.piston;
  if (piston.mode == PistonMode::kAbsent) piston.mode = PistonMode::kFree;
  check_positive(piston.thickness, "piston thickness");
  check_positive(piston.density, "piston density");
  if (!std::isfinite(y)) fail("piston height must be finite");
  piston.y = y;
  piston.velocity = 0.0;
  std::fill(piston_spring_.begin(), piston_spring_.end(), Vec3::Zero());
  update_sphere_constants();
  rebuild();
  forces_stale_ = true;
}

Piston& Simulation::controlled_piston(double value, const char* what) {
  if (system_.piston.mode == PistonMode::kAbsent) fail("no piston: call place_piston first");
  if (!std::isfinite(value)) fail("piston ", what, " must be finite");
  forces_stale_ = true;
  return system_.piston;
}

void Simulation::set_piston_free(double applied_force) {
  Piston& piston = controlled_piston(applied_force, "force");
  piston.mode = PistonMode::kFree;
  piston.applied_force = applied_force;
}

void Simulation::set_piston_velocity(double v) {
  Piston& piston = controlled_piston(v, "velocity");
  piston.mode = PistonMode::kPrescribedVelocity;
  piston.velocity = v;
}

void Simulation::kick_piston(double v) {
  Piston& piston = controlled_piston(v, "velocity");
  piston.mode = PistonMode::kFree;
  piston.velocity = v;
}

void Simulation::remove_piston() {
  system_.piston.mode = PistonMode::kAbsent;
  rebuild();
  forces_stale_ = true;
}

void Simulation::zero_velocities() {
  for (Vec3& v : system_.spheres.velocity) v.setZero();
  for (Vec3& w : system_.spheres.spin) w.setZero();
  forces_stale_ = true;
}

}  // namespace impact::dem
