// The planning subcommands as a user meets them: uncertainty with a fixed
// seed gives the same JSON twice, plan says "impossible" plainly, bodies and
// whatif --body use the spin-corrected escape speed, plot writes valid files,
// and every bad input gives one line on stderr and exit status 2.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <sys/wait.h>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

namespace {

using ::testing::HasSubstr;

struct Outcome {
  int status = -1;
  std::string out;
  std::string err;
};

// Runs `impact ARGUMENTS`, stdout through a pipe, stderr through a file.
Outcome run_impact(const std::string& arguments) {
  static int counter = 0;
  const std::string err_path =
      (std::filesystem::temp_directory_path() /
       ("planning_cli_" + std::to_string(::getpid()) + "_" + std::to_string(counter++) + ".err"))
          .string();
  const std::string command = std::string(IMPACT_EXECUTABLE) + " " + arguments + " 2>" + err_path;
  Outcome run;
  FILE* pipe = ::popen(command.c_str(), "r");
  if (pipe == nullptr) return run;
  char buffer[4096];
  std::size_t n = 0;
  while ((n = std::fread(buffer, 1, sizeof buffer, pipe)) > 0) run.out.append(buffer, n);
  const int status = ::pclose(pipe);
  run.status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  std::ifstream err(err_path);
  run.err.assign(std::istreambuf_iterator<char>(err), {});
  return run;
}

TEST(PlanningCli, UncertaintyIsReproducibleWithItsSeed) {
  const std::string arguments =
      "uncertainty --mission philae-67p --samples 300 --seed 42 --format json";
  const Outcome a = run_impact(arguments);
  const Outcome b = run_impact(arguments);
  ASSERT_EQ(a.status, 0) << a.err;
  EXPECT_EQ(a.out, b.out);
  const nlohmann::json result = nlohmann::json::parse(a.out).at(0);
  EXPECT_EQ(result["seed"], 42);
  EXPECT_LT(result["lofting_radius_m"]["p05"].get<double>(),
            result["lofting_radius_m"]["p95"].get<double>());
  EXPECT_TRUE(result["peak_speed_momentum_m_s"].is_null());  // Philae gives only an energy
}

TEST(PlanningCli, MissionsAndWhatifTakeSamples) {
  const Outcome missions = run_impact("missions --samples 50");
  ASSERT_EQ(missions.status, 0) << missions.err;
  EXPECT_THAT(missions.out, HasSubstr("seed 20220926"));
  const Outcome whatif = run_impact("whatif --case " + std::string(IMPACT_DATA_DIR) +
                                    "/missions/hayabusa-itokawa.toml --samples 50 --format json");
  ASSERT_EQ(whatif.status, 0) << whatif.err;
  EXPECT_TRUE(nlohmann::json::parse(whatif.out).contains("uncertainty"));
}

TEST(PlanningCli, PlanSolveAndImpossible) {
  const Outcome solve = run_impact(
      "plan solve --mission osiris-rex-bennu --for speed --target-radius-m 0.5 --format json");
  ASSERT_EQ(solve.status, 0) << solve.err;
  const nlohmann::json r = nlohmann::json::parse(solve.out);
  EXPECT_TRUE(r["possible"].get<bool>());
  EXPECT_GT(r["value"].get<double>(), 0.0);
  const Outcome impossible = run_impact(
      "plan solve --mission osiris-rex-bennu --for filling-fraction --target-radius-m 0.5");
  ASSERT_EQ(impossible.status, 0) << impossible.err;
  EXPECT_THAT(impossible.out, HasSubstr("impossible"));
}

TEST(PlanningCli, PlanDesignAndObserved) {
  const Outcome design = run_impact(
      "plan design --mission osiris-rex-bennu --vary speed:0.01:0.5 --vary contact-area:0.01:1 "
      "--max-lofting-radius-m 0.5");
  ASSERT_EQ(design.status, 0) << design.err;
  EXPECT_THAT(design.out, HasSubstr("active: contact_area_m2 at its upper bound"));
  EXPECT_THAT(design.out, HasSubstr("solver status:"));
  const Outcome observed = run_impact("plan observed --format json");
  ASSERT_EQ(observed.status, 0) << observed.err;
  const nlohmann::json o = nlohmann::json::parse(observed.out);
  EXPECT_NEAR(o["observed_radius_m"].get<double>(), 0.403, 0.001);
  EXPECT_LT(o["decay_length"]["value"].get<double>(), 1.77);
}

TEST(PlanningCli, BodiesAndWhatifWithABody) {
  const Outcome bodies = run_impact("bodies --format json");
  ASSERT_EQ(bodies.status, 0) << bodies.err;
  EXPECT_EQ(nlohmann::json::parse(bodies.out).size(), 9u);
  const std::string flags =
      "whatif --mass-kg 1300 --speed-m-s 0.1 --contact-area-m2 0.046 --grain-density-kg-m3 2000 "
      "--porosity 0.12 --format json --body ";
  const Outcome bennu = run_impact(flags + "bennu --latitude-deg 90");
  ASSERT_EQ(bennu.status, 0) << bennu.err;
  EXPECT_NEAR(nlohmann::json::parse(bennu.out)["escape_speed_m_s"].get<double>(), 0.1998, 1e-4);
}

TEST(PlanningCli, PlotCurvesWritesSvgAndPng) {
  const std::string base =
      (std::filesystem::temp_directory_path() / ("planning_cli_plot_" + std::to_string(::getpid())))
          .string() +
      "/curves";
  const Outcome plot = run_impact("plot curves --output " + base);
  ASSERT_EQ(plot.status, 0) << plot.err;
  EXPECT_TRUE(std::filesystem::exists(base + ".svg"));
  EXPECT_TRUE(std::filesystem::exists(base + ".png"));
}

// plot laws follows the fit's rule for the pulses (dem/experiments
// calibration_writer.hpp): with fewer than two at --peak-law-pressure it
// takes every pulse, and its title says which it took (checked here by the
// title); a compression whose P_i came out <= 0 is not drawn (log axes) and
// is counted in the legend, not an error.
TEST(PlanningCli, PlotLawsSaysWhichPulsesItDrawsAndCountsRowsLeftOut) {
  const std::filesystem::path folder =
      std::filesystem::temp_directory_path() / ("planning_cli_laws_" + std::to_string(::getpid()));
  std::filesystem::create_directories(folder);
  const std::string csv = (folder / "summary.csv").string();
  {
    std::ofstream out(csv);
    out << "id,confining_pressure_pa,piston_speed_m_s,induced_pressure_pa,"
           "impactor_energy_per_area_j_m2,impactor_momentum_per_area_kg_m_s,peak_speed_m_s\n"
           "c1,100,0.01,120,,,\nc2,100,0.1,-3.5,,,\nc3,100,1,5400,,,\n"
           "p1,100,,,1.5,2.1,250\np2,100,,,6,4.3,290\np3,10,,,3,3.0,270\n";
  }
  const std::string base = (folder / "laws").string();
  const Outcome plot =
      run_impact("plot laws --figure-format svg --data " + csv + " --output " + base);
  ASSERT_EQ(plot.status, 0) << plot.err;
  std::ifstream induced(base + "_induced_pressure.svg"), energy(base + "_peak_energy.svg");
  const std::string induced_svg{std::istreambuf_iterator<char>(induced), {}};
  const std::string energy_svg{std::istreambuf_iterator<char>(energy), {}};
  EXPECT_THAT(induced_svg, HasSubstr("1 with a value &lt;= 0 not drawn"));
  EXPECT_THAT(energy_svg, HasSubstr("every pulse: fewer than two at P_c = 10 Pa"));
  const Outcome at_100 = run_impact(
      "plot laws --figure-format svg --peak-law-pressure 100 --data " + csv + " --output " + base);
  ASSERT_EQ(at_100.status, 0) << at_100.err;
  std::ifstream energy_100(base + "_peak_energy.svg");
  EXPECT_THAT(std::string(std::istreambuf_iterator<char>(energy_100), {}),
              HasSubstr("pulses at P_c = 100 Pa"));
}

struct BadPlanningInput {
  const char* arguments;
  const char* message;
};

class PlanningCliBadInput : public ::testing::TestWithParam<BadPlanningInput> {};

TEST_P(PlanningCliBadInput, OneLineAndExitTwo) {
  const Outcome run = run_impact(GetParam().arguments);
  EXPECT_EQ(run.status, 2) << run.err;
  EXPECT_THAT(run.err, HasSubstr(GetParam().message));
  EXPECT_EQ(std::count(run.err.begin(), run.err.end(), '\n'), 1) << run.err;
  EXPECT_THAT(run.out, ::testing::Not(HasSubstr("nan")));
}

INSTANTIATE_TEST_SUITE_P(
    Inputs, PlanningCliBadInput,
    ::testing::Values(
        BadPlanningInput{"uncertainty --samples 0", "--samples must be at least 1"},
        BadPlanningInput{"plan solve --mission osiris-rex-bennu --for colour --target-radius-m 1",
                         "unknown parameter 'colour'"},
        BadPlanningInput{"plan solve --mission osiris-rex-bennu --for speed --target-radius-m -1",
                         "target lofting radius"},
        BadPlanningInput{"plan solve --mission philae-67p --for speed --target-radius-m 1",
                         "not its mass and speed"},
        BadPlanningInput{"plan design --mission osiris-rex-bennu --vary speed:1 "
                         "--max-lofting-radius-m 1",
                         "NAME:LOW:HIGH"},
        BadPlanningInput{"plan design --mission osiris-rex-bennu --vary speed:0.5:0.1 "
                         "--max-lofting-radius-m 1",
                         "empty or outside"},
        BadPlanningInput{"bodies --latitude-deg 100", "latitude"},
        BadPlanningInput{"whatif --energy-j 5 --contact-area-m2 0.02 --grain-density-kg-m3 2000 "
                         "--porosity 0.4 --body kamooalewa",
                         "no surface grain is bound"},
        BadPlanningInput{"whatif --energy-j 5 --contact-area-m2 0.02 --grain-density-kg-m3 2000 "
                         "--porosity 0.4 --body vesta",
                         "unknown body 'vesta'"},
        BadPlanningInput{"plot curves --figure-format gif", "unknown figure format 'gif'"},
        BadPlanningInput{"plot wave-speed --data /nonexistent.csv", "no such file"},
        BadPlanningInput{"plot laws --data /nonexistent.csv", "no such file"},
        BadPlanningInput{"plot laws --data x.csv --peak-law-pressure -1",
                         "--peak-law-pressure must be positive"}));

}  // namespace
