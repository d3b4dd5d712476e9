// The contact law between two spheres, or a sphere and a flat wall.
//
// Soft-sphere DEM (Cundall & Strack 1979, Geotechnique 29, 47) lets bodies
// overlap slightly and turns the overlap into a force. This header is the one
// place where every force term is written, each beside the equation it
// implements, in the spirit of the LAMMPS "granular" pair styles.
//
// Normal direction (Sanchez, Scheeres & Quillen 2022, eqs. 1-2 and the k_n,
// gamma_n definitions that follow them):
//
//   overlap          xi      = r_1 + r_2 - |x_1 - x_2|            (xi > 0: contact)
//   Hertz spring     f_e     = k_n xi^(3/2),
//                    k_n     = 2 Y sqrt(r_eff) / (3 (1 - nu^2)),   1/r_eff = 1/r_1 + 1/r_2
//                    (Hertz 1882; a flat wall or the piston has r_eff = r)
//   dashpot          f_d     = gamma_n xi_dot   (repulsive while approaching)
//     kHertzSqrt     gamma_n = A sqrt(xi)       (the paper's gamma_n = A_r sqrt(xi))
//     kTsuji         gamma_n = A xi^(1/4)       (Tsuji, Tanaka & Ishida 1992, Powder
//                                                Technol. 71, 239; LIGGGHTS, MercuryDPM)
//   normal force     f_n     = max(0, f_e + f_d)   (never attractive)
//
// The paper's A_r has unstated units, so the dashpot is parametrised by the
// coefficient of restitution e it must give in a head-on collision at a
// stated reference impact speed. Scaling the two-body equation
// m_eff xi'' = -k_n xi^(3/2) - A xi^p xi' with X = (m_eff v^2 / k_n)^(2/5),
// T = X / v gives x'' = -max(0, x^(3/2) + alpha x^p x'), x(0) = 0, x'(0) = 1,
// whose restitution depends on alpha alone:
//   kHertzSqrt (p = 1/2): alpha = A m_eff^(-2/5) k_n^(-3/5) v^(1/5), so e falls
//                         slowly as the impact speed v grows;
//   kTsuji     (p = 1/4): alpha = A / sqrt(m_eff k_n), independent of v.
// solve_damping_alpha() finds alpha for the requested e with GSL's Brent
// root finder; each contact then gets A from its own m_eff and k_n, so every
// pair has the requested e at the reference speed.
//
// Tangential direction (Cundall & Strack 1979; Silbert et al. 2001, Phys. Rev.
// E 64, 051302; Luding 2008, Granular Matter 10, 235): a linear spring is
// attached at first contact. Its elongation s is the time integral of the
// tangential relative velocity of the contact points; at every step the old
// elongation is rotated into the current tangent plane (keeping its length),
// then incremented:
//   s <- |s| (s - (s.n) n) / |s - (s.n) n| + v_t dt
//   f_t = -k_t s,   k_t = kappa k_n sqrt(xi)
// and truncated to the Coulomb cone |f_t| <= mu f_n by shortening s. The
// tangential stiffness is the LAMMPS pair gran/hertz/history convention
// (Kt = kappa Kn, both multiplied by sqrt(xi r_eff)); kappa = 2/7 is the
// default of Silbert et al. 2001 and of LAMMPS. mu = 0.5 is the default
// friction (Silbert et al. 2001 used 0.5 for their reference packings).
// Torques come from f_t acting at the contact point, at distance
// a_1 = r_1 - xi/2 and a_2 = r_2 - xi/2 from the centres, so that the pair's
// total torque vanishes and angular momentum is conserved.
#pragma once

#include <cmath>

namespace impact::dem {

// Bulk material of the spheres. Defaults: the paper's basalt-like grains
// (Y = 7.8e10 Pa, nu = 0.25 after Schultz 1995; density 3200 kg/m^3, the mean
// of LL chondrites).
struct Material {
  double youngs_modulus = 7.8e10;  // Y [Pa]
  double poisson_ratio = 0.25;     // nu [-], in (-1, 0.5)
  double density = 3200.0;         // rho [kg/m^3]
};

enum class DampingModel {
  kHertzSqrt,  // gamma_n = A sqrt(xi): the paper's law; e depends on impact speed
  kTsuji,      // gamma_n = A xi^(1/4): e independent of impact speed
};

struct ContactParams {
  DampingModel damping = DampingModel::kHertzSqrt;
  double restitution = 0.5;      // e at reference_speed, in (0, 1]; the paper's run value
  double reference_speed = 1.0;  // impact speed [m/s] at which e is imposed
  double friction = 0.5;         // mu, Coulomb coefficient (Silbert et al. 2001)
  double tangential_stiffness_ratio = 2.0 / 7.0;  // kappa = k_t / (k_n sqrt(xi)) (LAMMPS)
};

// Restitution of the dimensionless collision x'' = -max(0, x^(3/2) + alpha
// x^p x'), x(0) = 0, x'(0) = 1 (p = 1/2 or 1/4 by model), integrated by RK4.
double dimensionless_restitution(double alpha, DampingModel model);

// alpha >= 0 such that dimensionless_restitution(alpha) == e, e in (0, 1].
// GSL Brent root finding; throws InputError for e outside (0, 1] and
// NumericalError if GSL fails.
double solve_damping_alpha(double restitution, DampingModel model);

// Hertz's head-on contact duration t_c = 2.87 (m_eff^2 / (r_eff Y*^2 v))^(1/5)
// with Y* = Y / (2 (1 - nu^2)) for two bodies of the same material.
double hertz_contact_time(double m_eff, double r_eff, const Material& material,
                          double impact_speed);

inline double effective_radius(double r1, double r2) {
  return r1 * r2 / (r1 + r2);
}
inline double effective_mass(double m1, double m2) {
  return m1 * m2 / (m1 + m2);
}

// The contact law with its constants resolved once (alpha from the root
// finder is cached here).
class ContactModel {
 public:
  ContactModel() = default;
  ContactModel(const Material& material, const ContactParams& params);

  const Material& material() const { return material_; }
  const ContactParams& params() const { return params_; }
  bool tsuji() const { return params_.damping == DampingModel::kTsuji; }
  double alpha() const { return alpha_; }

  // k_n = 2 Y sqrt(r_eff) / (3 (1 - nu^2))   [N / m^(3/2)]
  double normal_stiffness(double r_eff) const { return kn_factor_ * std::sqrt(r_eff); }

  // Dashpot constant A of a contact with effective mass m_eff and stiffness
  // k_n, split as A = damping_scale() * damping_base(m_eff, k_n) so that a
  // change of restitution only rescales one number.
  double damping_base(double m_eff, double kn) const {
    return tsuji() ? std::sqrt(m_eff * kn) : std::pow(m_eff, 0.4) * std::pow(kn, 0.6);
  }
  double damping_scale() const { return damping_scale_; }

  // Restitution this model gives a head-on collision at impact speed v.
  double restitution_at(double impact_speed) const;

 private:
  Material material_;
  ContactParams params_;
  double kn_factor_ = 0.0;
  double alpha_ = 0.0;
  double damping_scale_ = 0.0;
};

// Output of one contact evaluation. f_n >= 0 is the normal force magnitude,
// (ftx, fty, ftz) the tangential force on body 1.
struct ContactForce {
  double fn;
  double ftx, fty, ftz;
};

// One contact: body 1 against body 2. n = unit vector from body 2 towards
// body 1, xi > 0 the overlap and sqrt_xi its square root (computed by the
// caller, which can batch it), (vx, vy, vz) the velocity of body 1's contact
// point relative to body 2's, kn and damping (= A) the pair constants,
// (sx, sy, sz) the tangential elongation (updated in place). Inline and
// allocation-free: this is the hot loop. Every branch is written as a
// select between values computed on both sides (with harmless operands on
// the side not taken), so that the pair loop can evaluate several contacts
// in one SIMD register (simulation.cpp) with the same rounding as one.
template <bool kTsujiDamping>
inline ContactForce contact_force(double nx, double ny, double nz, double xi, double sqrt_xi,
                                  double vx, double vy, double vz, double kn, double damping,
                                  double kt_ratio, double mu, double dt, double& spring_x,
                                  double& spring_y, double& spring_z) {
  // Hertz spring: f_e = k_n xi^(3/2)
  const double f_elastic = kn * xi * sqrt_xi;
  // Dashpot: f_d = gamma_n xi_dot, xi_dot = -(v_rel . n)
  const double vn = vx * nx + vy * ny + vz * nz;
  const double gamma = kTsujiDamping ? damping * std::sqrt(sqrt_xi) : damping * sqrt_xi;
  // f_n = max(0, f_e + f_d): the normal force never attracts
  const double fn_raw = f_elastic - gamma * vn;
  const double fn = fn_raw < 0.0 ? 0.0 : fn_raw;  // as `if (fn < 0) fn = 0`: a NaN stays NaN

  // Tangential spring: rotate the old elongation into the tangent plane,
  // keeping its length, then add v_t dt.
  double sx = spring_x, sy = spring_y, sz = spring_z;
  const double s2_old = sx * sx + sy * sy + sz * sz;
  const double sn = s2_old > 0.0 ? sx * nx + sy * ny + sz * nz : 0.0;
  // Restore the length: |s_new|^2 = |s|^2 (1 - eps), eps = (s.n)^2 / |s|^2
  // (0 for a new spring, whose projection is zero anyway). A step turns the
  // normal by a tiny angle, so eps is usually ~1e-12 and 1 / sqrt(1 - eps)
  // = 1 + eps/2 + 3 eps^2/8 + O(eps^3) is exact to rounding; larger turns
  // take the square root; a spring along n (eps = 1) is dropped.
  const double eps = s2_old > 0.0 ? sn * sn / (s2_old > 0.0 ? s2_old : 1.0) : 0.0;
  const double one_minus_eps = 1.0 - eps;
  const double root_scale = 1.0 / std::sqrt(one_minus_eps > 0.0 ? one_minus_eps : 1.0);
  const double scale = eps < 1e-5 ? 1.0 + eps * (0.5 + 0.375 * eps) : eps < 1.0 ? root_scale : 0.0;
  sx = (sx - sn * nx) * scale + (vx - vn * nx) * dt;
  sy = (sy - sn * ny) * scale + (vy - vn * ny) * dt;
  sz = (sz - sn * nz) * scale + (vz - vn * nz) * dt;
  // f_t = -k_t s, k_t = kappa k_n sqrt(xi); Coulomb: |f_t| <= mu f_n, by
  // shortening s to the cone (to zero when f_n = 0).
  const double kt = kt_ratio * kn * sqrt_xi;
  const double ft_max = mu * fn;
  const double s2 = sx * sx + sy * sy + sz * sz;
  const bool sliding = kt * kt * s2 > ft_max * ft_max;
  const double ks = kt * std::sqrt(s2);
  const double cone = ft_max > 0.0 ? ft_max / (ks > 0.0 ? ks : 1.0) : 0.0;
  const double shrink = sliding ? cone : 1.0;
  const bool drop = sliding && !(ft_max > 0.0);
  sx = drop ? 0.0 : sx * shrink;
  sy = drop ? 0.0 : sy * shrink;
  sz = drop ? 0.0 : sz * shrink;
  spring_x = sx;
  spring_y = sy;
  spring_z = sz;
  return {fn, -kt * sx, -kt * sy, -kt * sz};
}

}  // namespace impact::dem
