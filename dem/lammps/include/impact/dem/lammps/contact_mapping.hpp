// The project's contact law written as LAMMPS `pair_style granular`
// coefficients, and how exact that is.
//
// The project (dem/contact_model.hpp; docs/dem-engine.md): Hertz spring
// f_e = k_n xi^(3/2), k_n = 2 Y sqrt(r_eff) / (3 (1 - nu^2)); dashpot
// f_d = A sqrt(xi) xi_dot with A = alpha m_eff^(2/5) k_n^(3/5) v_ref^(-1/5),
// alpha solved so that every pair has restitution e at v_ref; f_n =
// max(0, f_e + f_d); Cundall-Strack spring k_t = kappa k_n sqrt(xi), Coulomb
// |f_t| <= mu f_n; no tangential dashpot, no rolling or twisting resistance.
//
// LAMMPS (https://docs.lammps.org/pair_granular.html, in the Debian 12
// build, version 29 Sep 2021): `hertz k_n eta_n0` gives F_ne = k_n a xi with
// a = sqrt(R xi) the contact radius, i.e. k_n^LAMMPS sqrt(R) xi^(3/2), the
// same factor sqrt(xi R_eff) by which pair gran/hertz/history multiplies its
// Kn (https://docs.lammps.org/pair_gran.html); `damping viscoelastic` gives
// F_damp = eta_n0 a m_eff xi_dot = eta_n0 m_eff sqrt(R_eff) sqrt(xi) xi_dot
// (gran/hertz/history's m_eff gamma_n sqrt(xi R_eff) xi_dot is the same
// form with gamma_n = eta_n0); `limit_damping` clamps the normal force at
// zero as the project does; `tangential mindlin k_t x_gamma_t mu_s` gives a
// spring k_t a = k_t sqrt(R_eff xi) on the integrated tangential
// displacement, with the Coulomb limit mu_s |F_n|. (`linear_history`, whose
// k_t is *not* multiplied by a in this version, would be ~4000 times
// stiffer at the paper's overlaps: a 1 mm/s slide reaches the Coulomb limit
// in one sample; measured, docs/lammps.md.) So:
//
//   k_n^LAMMPS = 2 Y / (3 (1 - nu^2))                   exact
//   k_t^LAMMPS = kappa k_n^LAMMPS (mindlin), x_gamma_t = 0   exact
//   mu_s = mu                                           exact
//   eta_n0 = A / (m_eff sqrt(R_eff))
//          = alpha v_ref^(-1/5) (k_n^LAMMPS)^(3/5) m_eff^(-3/5) R_eff^(-1/5)
//
// The last depends on the pair (roughly as r^-2 for equal spheres), but
// LAMMPS takes one damping constant per pair of atom *types*
// (gran/hertz/history takes one for the whole system, and this build's
// granular style has no `damping coeff_restitution`, which came later). The
// spheres are therefore split into `types` radius classes of equal width,
// and each pair of classes gets the geometric mean of the exact eta_n0 of
// its extreme pairs (smallest-lightest with smallest-lightest, largest-
// heaviest with largest-heaviest, and the mixed ones), which bounds the
// relative error of each contact's damping constant by
// sqrt(max / min) - 1 over the classes' extremes; the restitution at v_ref
// then lies between e(alpha (1 + err)) and e(alpha / (1 + err)).
// For the paper's 2-3 cm diameters (data/dem/column_1kPa.h5), one class
// (what gran/hertz/history allows) is off by up to +-50% in damping, e(1 m/s)
// in 0.38-0.62 instead of 0.5; eight classes (the default) bring it to
// +-6.3%, e in 0.482-0.518 (export-lammps writes the numbers of the actual
// sample into the script).
//
// Walls (https://docs.lammps.org/fix_wall_gran.html,
// https://docs.lammps.org/fix_wall_gran_region.html) use the same granular
// model with R_eff = r and m_eff = m (a wall has infinite mass). The
// project's bottom wall is the same; its piston has m_eff = m M / (m + M),
// which the wall's eta_n0 absorbs: eta = A(m_eff) / (m sqrt(r)). One wall
// fix per radius class (or per group of consecutive classes, fewer fixes
// for speed) carries that class's constant.
//
// Approximations that remain (besides the class width): LAMMPS takes the
// tangential relative velocity at the full radii (r_1 w_1 + r_2 w_2) x n,
// the project at r - xi/2 (relative difference xi / (2 r) ~ 1e-4); the
// tangential springs of the settled sample are not transferred (a data file
// cannot carry pair histories), so the LAMMPS run starts with unloaded
// springs (export-lammps --engine-sample writes the same state for the
// project's engine).
//
// The engine's other dashpot, Tsuji's A = alpha sqrt(m_eff k_n) xi^(1/4)
// (kTsuji), is LAMMPS' `damping tsuji`, F_d = alpha_L sqrt(m_eff k_n a) xi_dot
// = alpha_L sqrt(m_eff k_n(r_eff)) xi^(1/4) xi_dot, exactly, for every pair
// with one constant, once alpha_L = alpha. LAMMPS computes alpha_L from its
// coefficient c with a fit, alpha_L = 1.2728 - 4.2783 c + 11.087 c^2 -
// 22.348 c^3 + 27.467 c^4 - 18.022 c^5 + 4.8218 c^6 (not the restitution
// of this Hertzian form: c = 0.5 gives e = 0.646 in a head-on collision in
// LAMMPS, which is the dimensionless solution's e(0.3407)), so the export
// passes the c that gives the project's alpha (c = 0.2964 for e = 0.5,
// with which LAMMPS gave e = 0.49997 at 1 and at 0.1 m/s);
// restitutions below about 0.25 (alpha > 1.2728) cannot be mapped. Only the
// piston's m_eff = m M / (m + M) is absorbed per class, as above.
#pragma once

#include <cstddef>
#include <vector>

#include "impact/dem/contact_model.hpp"

namespace impact::dem::lammps {

// Radius classes (LAMMPS atom types 1 ... count()), equal widths between the
// smallest and the largest radius.
struct RadiusTypes {
  double r_lo = 0.0, r_hi = 0.0;  // range of the spheres [m]
  std::size_t types = 1;
  // Extremes of the spheres in each class (radius [m], mass [kg]).
  std::vector<double> r_min, r_max, m_min, m_max;
  std::vector<std::size_t> members;

  std::size_t count() const { return types; }
  // 1-based LAMMPS atom type of a sphere of radius r.
  int type_of(double r) const;
};

// InputError if the arrays are empty or differ in size, or types < 1.
RadiusTypes make_radius_types(const std::vector<double>& radius, const std::vector<double>& mass,
                              std::size_t types);

struct PairCoefficient {
  int type_i = 0, type_j = 0;  // type_i <= type_j
  double eta = 0.0;            // eta_n0 [1/(s m)], or LAMMPS' tsuji coefficient c
  double max_error = 0.0;      // relative error bound of the damping constant
};

// One wall fix serves the radius classes first_type ... last_type.
struct WallCoefficient {
  int first_type = 0, last_type = 0;
  double eta_bottom = 0.0, eta_piston = 0.0;  // [1/(s m)]
  double max_error_bottom = 0.0, max_error_piston = 0.0;
};

struct LammpsContactLaw {
  bool tsuji = false;  // damping tsuji (coefficients are LAMMPS' c) or viscoelastic (eta_n0)
  double kn = 0.0;     // hertz k_n [Pa]
  double kt = 0.0;     // mindlin k_t [Pa]
  double friction = 0.0;
  double alpha = 0.0, restitution = 0.0, reference_speed = 0.0;
  std::vector<PairCoefficient> pairs;
  std::vector<WallCoefficient> walls;
  double max_error = 0.0;       // over pairs and walls
  double pair_max_error = 0.0;  // over sphere pairs only
  double wall_max_error = 0.0;  // over wall contacts only
  double restitution_low = 0.0, restitution_high = 0.0;
  // The same bound with one class (one damping constant for every contact).
  double single_class_error = 0.0;
  double single_class_restitution_low = 0.0, single_class_restitution_high = 0.0;
};

// InputError for a Tsuji restitution LAMMPS cannot give. `wall_classes` (0: one per
// radius class) groups consecutive radius classes into fewer wall fixes:
// each LAMMPS wall fix loops over every atom every step, so 2 x 8 of them
// cost about as much as the pair style on the paper's column; fewer make
// the walls' damping bound wider (one class: as for one gamma_n).
LammpsContactLaw map_contact_law(const ContactModel& model, const RadiusTypes& types,
                                 double piston_mass, std::size_t wall_classes = 0);

// LAMMPS' damping tsuji: alpha_L of its coefficient c, and the c in [0, 1]
// that gives alpha (bisection; InputError outside the polynomial's range).
double lammps_tsuji_alpha(double coefficient);
double lammps_tsuji_coefficient(double alpha);

// The exact eta_n0 of one contact (m_j = 0: a wall of infinite mass;
// piston_mass > 0: the piston, with m_eff = m M / (m + M)).
double exact_pair_eta(const ContactModel& model, double r_i, double m_i, double r_j, double m_j);
double exact_wall_eta(const ContactModel& model, double r, double m, double wall_mass);

}  // namespace impact::dem::lammps
