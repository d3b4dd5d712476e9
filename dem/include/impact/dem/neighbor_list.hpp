// Neighbour search: a cell grid plus a Verlet list with a skin.
//
// Verlet (1967, Phys. Rev. 159, 98) lists every pair closer than
// r_i + r_j + skin; the list stays valid until some body has moved more than
// half the skin, because two bodies can then close at most one skin. Cells of
// side 2 r_max + skin make the build linear in the number of spheres
// (Allen & Tildesley, "Computer Simulation of Liquids", ch. 5). The
// horizontal directions are periodic: each pair keeps the image shift (0 or
// +-L) it was found with, so a pair straddling the boundary is seen as the
// same pair at the same distance until the next rebuild, where positions are
// wrapped back into the box.
//
// The list also owns each pair's contact history (the tangential spring of
// contact_model.hpp) and its last force. On a rebuild the new list is
// sorted by (i, j) and the history is carried over by key, so springs
// survive rebuilds and periodic wraps. The fixed pair order makes the force
// summation order independent of the number of threads (simulation.hpp).
//
// Inside the Verlet list sits a shorter near list: the pairs whose gap was
// below a smaller margin g when it was last made, and every pair still in
// contact. While no sphere has moved more than g/2 since then, no other pair
// can touch, so the force loop tests only these (a list of a list in the
// sense of the two-level Verlet schemes). It lists pairs in the Verlet
// list's order and only skips pairs that are certainly open, so the forces
// and their summation order are the same as over the whole list: it costs
// nothing in reproducibility, and in a dense bed at rest it halves the
// pairs the force loop tests (most of the skin's pairs are then open ones).
#pragma once

#include <cstdint>
#include <vector>

#include "impact/dem/contact_model.hpp"
#include "impact/dem/system.hpp"

namespace impact::dem {

// What the force loop writes for one pair (for the stress measurement and
// the checkpoint): one 64-byte cache line.
struct alignas(64) PairResult {
  double force[3];      // contact force on i, zero when apart
  double cross[3];      // n x f_t, for the torques
  double half_overlap;  // xi / 2, 0 when apart
  Vec3 force_on_i() const { return Vec3(force[0], force[1], force[2]); }
};

// Per-pair data, one array per quantity. Vectors are stored as 3 doubles.
struct PairArrays {
  std::vector<std::int32_t> i, j;        // i < j
  std::vector<double> shift_x, shift_z;  // separation x_i - x_j + shift is the nearest image
  std::vector<double> kn;                // k_n of the pair
  std::vector<double> damping_base;      // A / ContactModel::damping_scale()
  std::vector<double> spring;            // tangential elongation (3 per pair)
  // A second buffer of the springs, for a step loop that reads one and
  // writes the other (Simulation::advance on several threads); zero for
  // every pair not touching, like `spring`.
  std::vector<double> spring_next;
  std::vector<PairResult> result;      // last force evaluation
  std::vector<std::uint8_t> touching;  // 1 when result holds an open contact

  std::size_t size() const { return i.size(); }
  // x_i - x_j + shift of pair p at `position`: the separation at the
  // pair's periodic image.
  Vec3 separation(std::size_t p, const std::vector<Vec3>& position) const {
    Vec3 d = position[i[p]] - position[j[p]];
    d.x() += shift_x[p];
    d.z() += shift_z[p];
    return d;
  }
  void resize(std::size_t n);
  static std::uint64_t key(std::int32_t a, std::int32_t b) {
    return (static_cast<std::uint64_t>(a) << 32) | static_cast<std::uint32_t>(b);
  }
};

class NeighborList {
 public:
  // Rebuilds the list around `reference` positions (x and z already inside
  // the box). Histories of pairs present before are carried over.
  void build(const std::vector<Vec3>& reference, const std::vector<double>& radius,
             const std::vector<double>& mass, const Box& box, double skin,
             const ContactModel& model);
  // Drops all pairs and their histories.
  void clear();
  // Remakes the near list at `position` (the positions the pair shifts
  // refer to) with margin `gap`: the pairs with |x_i - x_j + shift| <
  // r_i + r_j + gap, and those still touching.
  void update_near(const std::vector<Vec3>& position, const std::vector<double>& radius,
                   double gap);
  // Pair indices of the near list, ascending; its positions; its margin.
  const std::vector<std::int32_t>& near() const { return near_; }
  const std::vector<Vec3>& near_reference() const { return near_reference_; }
  double near_gap() const { return near_gap_; }

  PairArrays& pairs() { return pairs_; }
  const PairArrays& pairs() const { return pairs_; }

  std::int64_t builds() const { return builds_; }

 private:
  PairArrays pairs_;
  PairArrays previous_;
  std::vector<std::int32_t> near_;
  std::vector<Vec3> near_reference_;
  double near_gap_ = 0.0;
  // scratch for the cell grid, reused across builds
  std::vector<std::int32_t> cell_start_, cell_items_, sphere_cell_, scratch_;
  std::int64_t builds_ = 0;
};

// Image shift for a periodic separation dx in (-L, L): the minimum image.
inline double minimum_image_shift(double dx, double length) {
  if (dx > 0.5 * length) return -length;
  if (dx < -0.5 * length) return length;
  return 0.0;
}

}  // namespace impact::dem
