// The project's own DEM calibration (data/calibration/dem_sanchez2022_protocol.toml,
// fitted by `impact dem sweep` from the paper-size study, docs/dem-reproduction.md)
// drives the estimator: it loads, its laws are in the physical range the
// study's fits allow, and every case of the shipped catalog gets a lofting
// radius from it (the DEM issue's "done" condition). The bounds are physical,
// not the fitted numbers: a transmitted fraction in (0, 1), a decay length of
// the order of the 1.8 m column the peak crossed, U_p laws that grow with the
// impactor's energy and momentum (positive exponents below 1), and a lofting
// radius that is finite and positive for grains of 5 mm (the paper's size).
#include <gtest/gtest.h>

#include <cmath>

#include "impact/missions/evaluation.hpp"
#include "test_support.hpp"

namespace impact::missions {
namespace {

const scaling::Calibration& dem_calibration() {
  static const scaling::Calibration calibration = scaling::load_calibration(
      std::string(IMPACT_DATA_DIR) + "/calibration/dem_sanchez2022_protocol.toml");
  return calibration;
}

TEST(DemCalibration, LawsInThePhysicalRange) {
  const scaling::Calibration& c = dem_calibration();
  EXPECT_GT(c.transmission_rate.value, 0.0);
  EXPECT_LT(c.transmission_rate.value, 1.0);
  EXPECT_GT(c.decay_length_m.value, 1.0);
  EXPECT_LT(c.decay_length_m.value, 2.5);
  for (const scaling::PowerLaw& law :
       {scaling::peak_speed_energy_law(c), scaling::peak_speed_momentum_law(c)}) {
    EXPECT_GT(law.coefficient, 0.0);
    EXPECT_GT(law.exponent, 0.0);
    EXPECT_LT(law.exponent, 1.0);
  }
  EXPECT_EQ(scaling::wave_speed_laws(c).size(), 3u);
}

TEST(DemCalibration, EveryShippedCaseLofts) {
  for (const ImpactCase& impact_case : testing::shipped_catalog()) {
    const CaseEvaluation e = evaluate_case(impact_case, dem_calibration(), 0.005);
    EXPECT_EQ(e.lofting.status, LoftingStatus::kLofted) << impact_case.id;
    EXPECT_TRUE(std::isfinite(e.lofting.radius_m)) << impact_case.id;
    EXPECT_GT(e.lofting.radius_m, 0.0) << impact_case.id;
  }
}

}  // namespace
}  // namespace impact::missions
