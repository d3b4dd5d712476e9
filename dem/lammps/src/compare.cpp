#include "impact/dem/lammps/compare.hpp"

#include <cmath>
#include <cstdio>
#include <fstream>

#include "impact/support/error.hpp"

namespace impact::dem::lammps {

namespace ex = impact::dem::experiments;

namespace {

double relative(double a, double b) {
  return (b - a) / a;
}

void check_comparable(const ex::RunRecord& a, const ex::RunRecord& b) {
  require(a.parameters.kind == b.parameters.kind,
          "the runs are of different kinds (" + a.parameters.kind + ", " + b.parameters.kind + ")");
  require(a.grid.count == b.grid.count && a.grid.thickness == b.grid.thickness,
          "the runs have different slice grids");
  require(a.samples.size() == b.samples.size(), "the runs have different numbers of samples (" +
                                                    std::to_string(a.samples.size()) + ", " +
                                                    std::to_string(b.samples.size()) + ")");
}

}  // namespace

RunComparison compare_runs(const ex::RunRecord& a, const std::string& file_a,
                           const ex::RunRecord& b, const std::string& file_b) {
  check_comparable(a, b);
  RunComparison c;
  c.a = ex::summarise_run(a, file_a);
  c.b = ex::summarise_run(b, file_b);
  c.wave_speed_difference = relative(c.a.wave_speed, c.b.wave_speed);
  c.stable_pressure_difference = relative(c.a.stable_pressure, c.b.stable_pressure);
  c.peak_speed_difference = relative(c.a.peak_speed, c.b.peak_speed);
  c.loss_difference = relative(c.a.loss_vs_impactor, c.b.loss_vs_impactor);
  return c;
}

void write_profile_csv(const std::string& path, const ex::RunRecord& a, const std::string& name_a,
                       const ex::RunRecord& b, const std::string& name_b, std::size_t profiles,
                       const Provenance& provenance) {
  check_comparable(a, b);
  require(profiles >= 1, "at least one profile is needed");
  std::ofstream out(path);
  require(out.good(), "cannot write " + path);
  out << "# " << provenance_banner(provenance) << "\n# command: " << provenance.command_line
      << "\n# P_yy per slice (compression positive) of " << name_a << " and " << name_b << "\n"
      << "time_s,slice_centre_m," << name_a << "_pyy_pa," << name_b << "_pyy_pa\n";
  const std::size_t last = a.samples.size() - 1;
  const double start = a.parameters.start_time;
  for (std::size_t p = 1; p <= profiles; ++p) {
    const std::size_t s = (last * p) / profiles;
    for (std::size_t k = 0; k < a.grid.count; ++k) {
      char line[160];
      std::snprintf(line, sizeof line, "%.6g,%.6g,%.8g,%.8g\n", a.samples[s].time - start,
                    a.grid.centre(k), a.samples[s].stress[k](1, 1), b.samples[s].stress[k](1, 1));
      out << line;
    }
    out << "\n";  // gnuplot: one data block per time
  }
  require(out.good(), "failed writing " + path);
}

}  // namespace impact::dem::lammps
