// Figures through gnuplot (figures.hpp): each file exists, is what its name
// says (PNG: the 8-byte signature of the PNG specification, ISO/IEC 15948;
// SVG: an <svg> root element and a closing </svg>), and names every case.
// gnuplot is installed by scripts/install-deps.sh, so the test requires it.
#include "impact/missions/figures.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>

#include "impact/missions/evaluation.hpp"
#include "test_support.hpp"

namespace impact::missions {
namespace {

using ::testing::HasSubstr;

bool is_png(const std::string& path) {
  const std::string bytes = testing::read_text(path);
  return bytes.size() > 8 && bytes.compare(0, 8, "\x89PNG\r\n\x1a\n") == 0;
}

void expect_svg(const std::string& path) {
  const std::string text = testing::read_text(path);
  EXPECT_THAT(text, HasSubstr("<svg"));
  EXPECT_THAT(text, HasSubstr("</svg>"));
}

std::string output_base(const std::string& name) {
  return testing::temp_path("impact_figures_" + std::to_string(::getpid()) + "/" + name);
}

TEST(Figures, EscapeCurvesNameEveryCaseInSvgAndPng) {
  std::vector<CaseCurve> curves;
  const scaling::TransmissionLaw law = scaling::transmission_law(testing::paper_calibration());
  for (const ImpactCase& c : testing::shipped_catalog()) {
    CaseCurve curve;
    curve.evaluation = evaluate_case(c, testing::paper_calibration(), 0.005);
    curve.curve = escape_curve(curve.evaluation.inputs, law, 1e-3, 20.0, 50);
    curves.push_back(curve);
  }
  const std::vector<std::string> files = plot_escape_curves(
      curves, 0.005, output_base("curves"), {FigureFormat::kSvg, FigureFormat::kPng});
  ASSERT_EQ(files.size(), 2u);
  expect_svg(files[0]);
  const std::string svg = testing::read_text(files[0]);
  for (const ImpactCase& c : testing::shipped_catalog()) EXPECT_THAT(svg, HasSubstr(c.id));
  EXPECT_THAT(svg, HasSubstr("distance R from the contact"));  // labelled axes with units
  EXPECT_THAT(svg, HasSubstr("(m)"));
  EXPECT_TRUE(is_png(files[1]));
}

TEST(Figures, CommittedReadmeFigureNamesEveryCase) {
  // docs/figures/escape_curves.svg is `impact plot curves --output docs/figures/escape_curves`.
  const std::string path = std::string(IMPACT_TEST_DATA_DIR) + "/../docs/figures/escape_curves";
  expect_svg(path + ".svg");
  const std::string svg = testing::read_text(path + ".svg");
  for (const ImpactCase& c : testing::shipped_catalog()) EXPECT_THAT(svg, HasSubstr(c.id));
  EXPECT_TRUE(is_png(path + ".png"));
}

TEST(Figures, WaveSpeedWithMeasuredPoints) {
  const std::string csv = testing::temp_path("impact_figures_measured.csv");
  {
    std::ofstream out(csv);
    // The columns of a DEM summary (dem/experiments): a pulse row has no wave speed.
    // A compression whose front speed came out 0 is left out, and counted.
    out << "# a DEM summary\nid,kind,stable_pressure_pa,wave_speed_m_s,peak_speed_m_s\n"
           "a,compression,10,60,\nb,compression,1000,150,\nc,pulse,,,200\n"
           "d,compression,100,0,\n";
  }
  const MeasuredPoints measured = read_wave_speed_csv(csv);
  EXPECT_EQ(measured.x, (std::vector<double>{10.0, 1000.0}));
  EXPECT_EQ(measured.y, (std::vector<double>{60.0, 150.0}));
  EXPECT_EQ(measured.left_out, 1u);
  const std::vector<std::string> files = plot_wave_speed(testing::paper_calibration(), &measured,
                                                         output_base("wave"), {FigureFormat::kSvg});
  expect_svg(files.at(0));
  const std::string svg = testing::read_text(files[0]);
  for (const char* label :
       {"c fitted", "c = 1/2", "c = 1/3", "measured (1 with a value &lt;= 0 not drawn)"}) {
    EXPECT_THAT(svg, HasSubstr(label));
  }
}

TEST(Figures, PowerLawPointsFilteredByConfiningPressure) {
  const std::string csv = testing::temp_path("impact_figures_pulses.csv");
  {
    std::ofstream out(csv);
    // A DEM summary's pulses at two confining pressures and a compression,
    // which has no U_p; the last cell of a row may be empty.
    out << "id,confining_pressure_pa,impactor_energy_per_area_j_m2,peak_speed_m_s,loss\n"
           "a,10,1.5,250,0.9\nb,10,6,290,\nc,100,1.5,300,0.9\nd,10,,,\n";
  }
  const MeasuredPoints points = read_csv_points(csv, "impactor_energy_per_area_j_m2",
                                                "peak_speed_m_s", "confining_pressure_pa", 10.0);
  EXPECT_EQ(points.x, (std::vector<double>{1.5, 6.0}));
  EXPECT_EQ(points.y, (std::vector<double>{250.0, 290.0}));
  // No row at 1000 Pa: empty (plot laws then falls back to every pulse).
  EXPECT_TRUE(read_csv_points(csv, "impactor_energy_per_area_j_m2", "peak_speed_m_s",
                              "confining_pressure_pa", 1000.0)
                  .x.empty());
  PowerLawFigure figure;
  figure.title = "Speed of the energy peak";
  figure.law_text = "U_p = k E*^alpha";
  figure.x_label = "E*";
  figure.y_label = "U_p";
  figure.fitted = {230.0, 0.1};
  figure.reference = scaling::peak_speed_energy_law(testing::paper_calibration());
  figure.fitted_label = "ours";
  figure.reference_label = "paper";
  figure.measured = points;
  const std::vector<std::string> files =
      plot_power_law(figure, output_base("power_law"), {FigureFormat::kSvg});
  const std::string svg = testing::read_text(files.at(0));
  expect_svg(files[0]);
  for (const char* label : {"ours: 230 x^0.1", "paper: 236.7 x^0.11", "measured"}) {
    EXPECT_THAT(svg, HasSubstr(label));
  }
}

// A compression whose induced pressure came out zero or negative is left
// out of a log-log figure, as the P_i fit leaves it out, and counted in the
// legend; a cell that is not a number is still an error, and a figure with
// nothing to draw says so.
TEST(Figures, PowerLawPointsLeaveOutValuesAtOrBelowZero) {
  const std::string csv = testing::temp_path("impact_figures_compressions.csv");
  {
    std::ofstream out(csv);
    out << "id,piston_speed_m_s,induced_pressure_pa\n"
           "a,0.01,120\nb,0.1,-3.5\nc,1,0\nd,2,5400\n";
  }
  const MeasuredPoints points = read_csv_points(csv, "piston_speed_m_s", "induced_pressure_pa");
  EXPECT_EQ(points.x, (std::vector<double>{0.01, 2.0}));
  EXPECT_EQ(points.y, (std::vector<double>{120.0, 5400.0}));
  EXPECT_EQ(points.left_out, 2u);
  PowerLawFigure figure;
  figure.title = "Pressure induced by a compressing piston";
  figure.law_text = "P_i = k v_c^m";
  figure.fitted = {3000.0, 1.0};
  figure.reference = figure.fitted;
  figure.measured = points;
  const std::vector<std::string> files =
      plot_power_law(figure, output_base("power_law_left_out"), {FigureFormat::kSvg});
  EXPECT_THAT(testing::read_text(files.at(0)), HasSubstr("2 with a value &lt;= 0 not drawn"));
  figure.measured = MeasuredPoints{};
  EXPECT_THAT(testing::input_error([&] {
                plot_power_law(figure, output_base("power_law_empty"), {FigureFormat::kSvg});
              }),
              HasSubstr("no measured points"));

  {
    std::ofstream out(csv);
    out << "id,piston_speed_m_s,induced_pressure_pa\na,0.01,120\nb,0.1,high\n";
  }
  EXPECT_THAT(testing::input_error(
                  [&] { read_csv_points(csv, "piston_speed_m_s", "induced_pressure_pa"); }),
              HasSubstr(":3: expected a number, got 'high'"));
  {
    std::ofstream out(csv);
    out << "id,piston_speed_m_s,induced_pressure_pa\nb,0.1,-3.5\n";
  }
  EXPECT_THAT(testing::input_error(
                  [&] { read_csv_points(csv, "piston_speed_m_s", "induced_pressure_pa"); }),
              HasSubstr("no row with positive piston_speed_m_s and induced_pressure_pa"));
}

TEST(Figures, UncertaintyDistributionsNameEveryCase) {
  std::vector<UncertaintyResult> results;
  for (const char* id : {"philae-67p", "hayabusa-itokawa"}) {
    results.push_back(propagate_uncertainty(find_case(testing::shipped_catalog(), id),
                                            testing::paper_calibration(), {300, 3, false, 0.005}));
  }
  const std::vector<std::string> files = plot_uncertainty(results, output_base("uncertainty"),
                                                          {FigureFormat::kPng, FigureFormat::kSvg});
  EXPECT_TRUE(is_png(files.at(0)));
  const std::string svg = testing::read_text(files.at(1));
  EXPECT_THAT(svg, HasSubstr("philae-67p"));
  EXPECT_THAT(svg, HasSubstr("hayabusa-itokawa"));
}

TEST(Figures, MissingGnuplotNamesTheDebianPackage) {
  const std::string saved = std::getenv("PATH") != nullptr ? std::getenv("PATH") : "";
  ::setenv("PATH", "/nonexistent", 1);
  const std::string message = testing::input_error([] { find_gnuplot(); });
  ::setenv("PATH", saved.c_str(), 1);
  EXPECT_THAT(message, HasSubstr("gnuplot-nox"));
}

TEST(Figures, BadInputsAreInputErrors) {
  EXPECT_THAT(testing::input_error([] { parse_figure_formats("gif"); }), HasSubstr("gif"));
  const std::string csv = testing::temp_path("impact_figures_bad.csv");
  {
    std::ofstream out(csv);
    out << "p,v\n1,2\n";
  }
  EXPECT_THAT(testing::input_error([&] { read_wave_speed_csv(csv); }), HasSubstr("pressure_pa"));
}

}  // namespace
}  // namespace impact::missions
