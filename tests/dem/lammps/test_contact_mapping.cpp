// The LAMMPS constants of the contact law (contact_mapping.hpp).
//
// - exact_pair_eta gives the LAMMPS viscoelastic damping eta_n0 m_eff
//   sqrt(R_eff) equal to the project's dashpot constant A of the same pair
//   (1e-12 relative: one division);
// - with radius classes, every pair of spheres drawn from the paper's 2-3 cm
//   diameters gets, from its classes' constant, a damping within the stated
//   bound of its exact value (the bound is the maximum over the classes'
//   extremes, and the damping is monotone in the radii, so it must hold for
//   every pair: checked on 2000 random pairs with 1e-12 slack);
// - the bound shrinks with more classes, and one class (one gamma_n, as pair
//   gran/hertz/history has) is off by about +-50% for a 1.5x radius range:
//   eta ~ m_eff^(-3/5) R_eff^(-1/5) ~ r^-2 for equal pairs, sqrt(2.25) - 1 =
//   0.5 (within 0.01: mixed pairs and the actual extremes);
// - the restitution interval brackets the requested e.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "impact/dem/lammps/contact_mapping.hpp"
#include "impact/support/error.hpp"

namespace impact::dem::lammps {
namespace {

struct Grains {
  std::vector<double> radius, mass;
};

Grains paper_grains(std::size_t n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> diameter(0.02, 0.03);
  Grains g;
  for (std::size_t i = 0; i < n; ++i) {
    const double r = 0.5 * diameter(rng);
    g.radius.push_back(r);
    g.mass.push_back(3200.0 * 4.0 / 3.0 * M_PI * r * r * r);
  }
  return g;
}

TEST(ContactMapping, ExactEtaReproducesTheProjectsDashpot) {
  const ContactModel model(Material{}, ContactParams{});
  const double r1 = 0.011, r2 = 0.014;
  const double m1 = 3200.0 * 4.0 / 3.0 * M_PI * std::pow(r1, 3);
  const double m2 = 3200.0 * 4.0 / 3.0 * M_PI * std::pow(r2, 3);
  const double r_eff = effective_radius(r1, r2), m_eff = effective_mass(m1, m2);
  const double a = model.damping_scale() * model.damping_base(m_eff, model.normal_stiffness(r_eff));
  EXPECT_NEAR(exact_pair_eta(model, r1, m1, r2, m2) * m_eff * std::sqrt(r_eff) / a, 1.0, 1e-12);
  // The wall: LAMMPS uses m_eff = m; the piston's m M / (m + M) is absorbed.
  const double a_piston = model.damping_scale() *
                          model.damping_base(effective_mass(m1, 2.88), model.normal_stiffness(r1));
  EXPECT_NEAR(exact_wall_eta(model, r1, m1, 2.88) * m1 * std::sqrt(r1) / a_piston, 1.0, 1e-12);
}

TEST(ContactMapping, EveryPairIsWithinTheStatedBound) {
  const ContactModel model(Material{}, ContactParams{});
  const Grains g = paper_grains(3000, 7);
  const RadiusTypes types = make_radius_types(g.radius, g.mass, 8);
  const LammpsContactLaw law = map_contact_law(model, types, 2.88);
  ASSERT_EQ(law.pairs.size(), 36u);
  std::mt19937 rng(11);
  std::uniform_int_distribution<std::size_t> pick(0, g.radius.size() - 1);
  for (int k = 0; k < 2000; ++k) {
    const std::size_t i = pick(rng), j = pick(rng);
    int ti = types.type_of(g.radius[i]), tj = types.type_of(g.radius[j]);
    if (ti > tj) std::swap(ti, tj);
    const PairCoefficient* c = nullptr;
    for (const PairCoefficient& p : law.pairs) {
      if (p.type_i == ti && p.type_j == tj) c = &p;
    }
    ASSERT_NE(c, nullptr);
    const double ratio =
        c->eta / exact_pair_eta(model, g.radius[i], g.mass[i], g.radius[j], g.mass[j]);
    EXPECT_LE(ratio, 1.0 + c->max_error + 1e-12);
    EXPECT_GE(ratio, 1.0 / (1.0 + c->max_error) - 1e-12);
  }
  EXPECT_LT(law.max_error, 0.07);
  EXPECT_NEAR(law.single_class_error, 0.5, 0.01);
  EXPECT_LT(law.restitution_low, 0.5);
  EXPECT_GT(law.restitution_high, 0.5);
  EXPECT_LT(law.single_class_restitution_low, law.restitution_low);
  EXPECT_GT(law.single_class_restitution_high, law.restitution_high);
  // Exact constants: k_n = 2 Y / (3 (1 - nu^2)), k_t = 2/7 k_n.
  EXPECT_NEAR(law.kn, 2.0 * 7.8e10 / (3.0 * (1.0 - 0.0625)), 1e-3);
  EXPECT_NEAR(law.kt, 2.0 / 7.0 * law.kn, 1e-3);

  const LammpsContactLaw finer =
      map_contact_law(model, make_radius_types(g.radius, g.mass, 16), 2.88);
  EXPECT_LT(finer.max_error, 0.6 * law.max_error);
}

// The Tsuji dashpot is LAMMPS' damping tsuji with the coefficient c whose
// fit alpha_L(c) is the project's alpha: exact for pairs and the bottom wall
// (bound 0), the piston within its m_eff bound (sqrt(M / (m + M)) ~ 1%).
// The fit's values are LAMMPS' (pair_granular; checked here against a
// LAMMPS head-on collision, docs/lammps.md): alpha_L(0.5) = 0.34074. A
// restitution of 0.1 needs alpha = 2.78 > alpha_L(0) = 1.2728: refused.
TEST(ContactMapping, TsujiMapsExactlyThroughLammpsFit) {
  EXPECT_NEAR(lammps_tsuji_alpha(0.5), 0.34074, 1e-5);
  ContactParams tsuji;
  tsuji.damping = DampingModel::kTsuji;
  const ContactModel model(Material{}, tsuji);
  const Grains g = paper_grains(100, 1);
  const LammpsContactLaw law = map_contact_law(model, make_radius_types(g.radius, g.mass, 4), 2.88);
  EXPECT_TRUE(law.tsuji);
  ASSERT_FALSE(law.pairs.empty());
  EXPECT_NEAR(lammps_tsuji_alpha(law.pairs.front().eta), model.alpha(), 1e-12);
  EXPECT_EQ(law.pair_max_error, 0.0);
  EXPECT_GT(law.wall_max_error, 0.0);
  EXPECT_LT(law.wall_max_error, 0.01);
  EXPECT_NEAR(law.restitution_low, 0.5, 0.01);
  EXPECT_NEAR(law.restitution_high, 0.5, 0.01);
  tsuji.restitution = 0.1;
  EXPECT_THROW(map_contact_law(ContactModel(Material{}, tsuji),
                               make_radius_types(g.radius, g.mass, 4), 2.88),
               InputError);
}

TEST(ContactMapping, RefusesBadClasses) {
  const Grains g = paper_grains(10, 1);
  EXPECT_THROW(make_radius_types(g.radius, g.mass, 0), InputError);
  EXPECT_THROW(make_radius_types({}, {}, 2), InputError);
  // Equal spheres: one class whatever was asked, and no error.
  const RadiusTypes one = make_radius_types({0.01, 0.01}, {0.013, 0.013}, 8);
  EXPECT_EQ(one.count(), 1u);
  EXPECT_NEAR(map_contact_law(ContactModel(Material{}, ContactParams{}), one, 2.88).max_error, 0.0,
              1e-12);
}

}  // namespace
}  // namespace impact::dem::lammps
