#include "impact/dem/lammps/contact_mapping.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "impact/support/error.hpp"

namespace impact::dem::lammps {

int RadiusTypes::type_of(double r) const {
  if (types <= 1 || r_hi <= r_lo) return 1;
  const double width = (r_hi - r_lo) / static_cast<double>(types);
  const auto k = static_cast<std::size_t>(std::floor((r - r_lo) / width));
  return static_cast<int>(std::min(k, types - 1)) + 1;
}

RadiusTypes make_radius_types(const std::vector<double>& radius, const std::vector<double>& mass,
                              std::size_t types) {
  require(!radius.empty(), "no spheres to classify by radius");
  require(radius.size() == mass.size(), "radius and mass arrays differ in size");
  require(types >= 1, "the number of radius types must be at least 1");
  RadiusTypes out;
  out.r_lo = *std::min_element(radius.begin(), radius.end());
  out.r_hi = *std::max_element(radius.begin(), radius.end());
  out.types = out.r_hi > out.r_lo ? types : 1;
  const double inf = std::numeric_limits<double>::infinity();
  out.r_min.assign(out.types, inf);
  out.r_max.assign(out.types, -inf);
  out.m_min.assign(out.types, inf);
  out.m_max.assign(out.types, -inf);
  out.members.assign(out.types, 0);
  for (std::size_t i = 0; i < radius.size(); ++i) {
    const std::size_t k = static_cast<std::size_t>(out.type_of(radius[i]) - 1);
    out.r_min[k] = std::min(out.r_min[k], radius[i]);
    out.r_max[k] = std::max(out.r_max[k], radius[i]);
    out.m_min[k] = std::min(out.m_min[k], mass[i]);
    out.m_max[k] = std::max(out.m_max[k], mass[i]);
    ++out.members[k];
  }
  // An empty class takes its nominal edges (no sphere uses its constants).
  const double width = (out.r_hi - out.r_lo) / static_cast<double>(out.types);
  for (std::size_t k = 0; k < out.types; ++k) {
    if (out.members[k] > 0) continue;
    out.r_min[k] = out.r_lo + width * static_cast<double>(k);
    out.r_max[k] = out.r_min[k] + width;
    const double rho = mass[0] / (4.0 / 3.0 * M_PI * std::pow(radius[0], 3));
    out.m_min[k] = rho * 4.0 / 3.0 * M_PI * std::pow(out.r_min[k], 3);
    out.m_max[k] = rho * 4.0 / 3.0 * M_PI * std::pow(out.r_max[k], 3);
  }
  return out;
}

double exact_pair_eta(const ContactModel& model, double r_i, double m_i, double r_j, double m_j) {
  const double r_eff = effective_radius(r_i, r_j);
  const double m_eff = effective_mass(m_i, m_j);
  const double kn = model.normal_stiffness(r_eff);
  const double a = model.damping_scale() * model.damping_base(m_eff, kn);
  return a / (m_eff * std::sqrt(r_eff));
}

double exact_wall_eta(const ContactModel& model, double r, double m, double wall_mass) {
  const double m_eff = wall_mass > 0.0 ? effective_mass(m, wall_mass) : m;
  const double kn = model.normal_stiffness(r);
  const double a = model.damping_scale() * model.damping_base(m_eff, kn);
  // LAMMPS' wall contact has m_eff = m.
  return a / (m * std::sqrt(r));
}

namespace {

struct Span {
  double lo = std::numeric_limits<double>::infinity();
  double hi = 0.0;
  void add(double v) {
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  double geometric_mean() const { return std::sqrt(lo * hi); }
  double error() const { return std::sqrt(hi / lo) - 1.0; }
};

}  // namespace

double lammps_tsuji_alpha(double coefficient) {
  const double e = coefficient;
  return 1.2728 - 4.2783 * e + 11.087 * e * e - 22.348 * std::pow(e, 3) + 27.467 * std::pow(e, 4) -
         18.022 * std::pow(e, 5) + 4.8218 * std::pow(e, 6);
}

double lammps_tsuji_coefficient(double alpha) {
  // The polynomial falls monotonically from 1.2728 at 0 to 3e-4 at 1.
  require(alpha > lammps_tsuji_alpha(1.0) && alpha < lammps_tsuji_alpha(0.0),
          "the Tsuji dashpot's alpha = " + describe(alpha) +
              " lies outside what LAMMPS' damping tsuji can give (" +
              describe(lammps_tsuji_alpha(1.0)) + " ... " + describe(lammps_tsuji_alpha(0.0)) +
              "; restitutions below about 0.25 do not map)");
  double lo = 0.0, hi = 1.0;
  for (int k = 0; k < 200 && hi - lo > 1e-15; ++k) {
    const double mid = 0.5 * (lo + hi);
    (lammps_tsuji_alpha(mid) > alpha ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

namespace {

// The Tsuji dashpot, A = alpha sqrt(m_eff k_n), is LAMMPS' `damping tsuji`
// exactly for every sphere pair and the bottom wall; only the piston's
// m_eff = m M / (m + M) differs from LAMMPS' m, absorbed per class.
void map_tsuji(const ContactModel& model, const RadiusTypes& types, double piston_mass,
               std::size_t w_count, LammpsContactLaw& law) {
  law.tsuji = true;
  const double exact = lammps_tsuji_coefficient(law.alpha);
  const std::size_t n = types.count();
  for (std::size_t a = 0; a < n; ++a) {
    for (std::size_t b = a; b < n; ++b) {
      law.pairs.push_back({static_cast<int>(a + 1), static_cast<int>(b + 1), exact, 0.0});
    }
  }
  Span all_piston;
  for (std::size_t w = 0; w < w_count; ++w) {
    const std::size_t first = w * n / w_count, last = (w + 1) * n / w_count;
    Span piston;
    for (std::size_t a = first; a < last; ++a) {
      for (const double m : {types.m_min[a], types.m_max[a]}) {
        const double alpha = model.alpha() * std::sqrt(effective_mass(m, piston_mass) / m);
        piston.add(alpha);
        all_piston.add(alpha);
      }
    }
    law.walls.push_back({static_cast<int>(first + 1), static_cast<int>(last), exact,
                         lammps_tsuji_coefficient(piston.geometric_mean()), 0.0, piston.error()});
    law.wall_max_error = std::max(law.wall_max_error, piston.error());
  }
  law.max_error = law.wall_max_error;
  law.single_class_error = all_piston.error();
}

// The damping constant scales alpha: e(alpha (1 + err)) is the most
// dissipative contact, e(alpha / (1 + err)) the least.
void set_restitution_bounds(DampingModel form, LammpsContactLaw& law) {
  law.restitution_low = dimensionless_restitution(law.alpha * (1.0 + law.max_error), form);
  law.restitution_high = dimensionless_restitution(law.alpha / (1.0 + law.max_error), form);
  law.single_class_restitution_low =
      dimensionless_restitution(law.alpha * (1.0 + law.single_class_error), form);
  law.single_class_restitution_high =
      dimensionless_restitution(law.alpha / (1.0 + law.single_class_error), form);
}

}  // namespace

LammpsContactLaw map_contact_law(const ContactModel& model, const RadiusTypes& types,
                                 double piston_mass, std::size_t wall_classes) {
  const Material& material = model.material();
  const ContactParams& params = model.params();
  LammpsContactLaw law;
  law.kn = 2.0 * material.youngs_modulus /
           (3.0 * (1.0 - material.poisson_ratio * material.poisson_ratio));
  law.kt = params.tangential_stiffness_ratio * law.kn;
  law.friction = params.friction;
  law.alpha = model.alpha();
  law.restitution = params.restitution;
  law.reference_speed = params.reference_speed;

  const std::size_t n = types.count();
  const std::size_t w_count = wall_classes == 0 ? n : std::min(wall_classes, n);
  const DampingModel form = params.damping;
  if (model.tsuji()) {
    map_tsuji(model, types, piston_mass, w_count, law);
    set_restitution_bounds(form, law);
    return law;
  }
  Span all;
  for (std::size_t a = 0; a < n; ++a) {
    for (std::size_t b = a; b < n; ++b) {
      Span s;
      for (int ca = 0; ca < 2; ++ca) {
        for (int cb = 0; cb < 2; ++cb) {
          const double ri = ca ? types.r_max[a] : types.r_min[a];
          const double mi = ca ? types.m_max[a] : types.m_min[a];
          const double rj = cb ? types.r_max[b] : types.r_min[b];
          const double mj = cb ? types.m_max[b] : types.m_min[b];
          const double eta = exact_pair_eta(model, ri, mi, rj, mj);
          s.add(eta);
          all.add(eta);
        }
      }
      law.pairs.push_back(
          {static_cast<int>(a + 1), static_cast<int>(b + 1), s.geometric_mean(), s.error()});
      law.pair_max_error = std::max(law.pair_max_error, s.error());
    }
  }
  Span all_bottom, all_piston;
  for (std::size_t w = 0; w < w_count; ++w) {
    // radius classes [first, last) in this wall class, as even as possible
    const std::size_t first = w * n / w_count, last = (w + 1) * n / w_count;
    Span bottom, piston;
    for (std::size_t a = first; a < last; ++a) {
      for (int c = 0; c < 2; ++c) {
        const double r = c ? types.r_max[a] : types.r_min[a];
        const double m = c ? types.m_max[a] : types.m_min[a];
        bottom.add(exact_wall_eta(model, r, m, 0.0));
        piston.add(exact_wall_eta(model, r, m, piston_mass));
        all_bottom.add(exact_wall_eta(model, r, m, 0.0));
        all_piston.add(exact_wall_eta(model, r, m, piston_mass));
      }
    }
    law.walls.push_back({static_cast<int>(first + 1), static_cast<int>(last),
                         bottom.geometric_mean(), piston.geometric_mean(), bottom.error(),
                         piston.error()});
    law.wall_max_error = std::max({law.wall_max_error, bottom.error(), piston.error()});
  }
  law.max_error = std::max(law.pair_max_error, law.wall_max_error);
  law.single_class_error = std::max({all.error(), all_bottom.error(), all_piston.error()});
  set_restitution_bounds(form, law);
  return law;
}

}  // namespace impact::dem::lammps
