#include "impact/dem/experiments/summary.hpp"

#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>

#include "impact/support/csv.hpp"
#include "impact/support/error.hpp"

namespace impact::dem::experiments {
namespace {

using Number = double RunSummary::*;
constexpr std::array<std::pair<const char*, Number>, 21> kNumbers{{
    {"confining_pressure_pa", &RunSummary::confining_pressure},
    {"piston_speed_m_s", &RunSummary::piston_speed},
    {"piston_thickness_m", &RunSummary::piston_thickness},
    {"piston_mass_kg", &RunSummary::piston_mass},
    {"initial_height_m", &RunSummary::initial_height},
    {"start_bottom_pressure_pa", &RunSummary::start_bottom_pressure},
    {"start_piston_pressure_pa", &RunSummary::start_piston_pressure},
    {"wave_speed_m_s", &RunSummary::wave_speed},
    {"wave_speed_sd_m_s", &RunSummary::wave_speed_sd},
    {"front_samples", &RunSummary::front_samples},
    {"stable_pressure_pa", &RunSummary::stable_pressure},
    {"stable_pressure_sd_pa", &RunSummary::stable_pressure_sd},
    {"induced_pressure_pa", &RunSummary::induced_pressure},
    {"stable_horizontal_stress_pa", &RunSummary::stable_horizontal_stress},
    {"induced_horizontal_stress_pa", &RunSummary::induced_horizontal_stress},
    {"travel_distance_m", &RunSummary::travel_distance},
    {"peak_speed_m_s", &RunSummary::peak_speed},
    {"impactor_energy_per_area_j_m2", &RunSummary::impactor_energy_per_area},
    {"impactor_momentum_per_area_kg_m_s", &RunSummary::impactor_momentum_per_area},
    {"loss_vs_grains", &RunSummary::loss_vs_grains},
    {"loss_vs_impactor", &RunSummary::loss_vs_impactor},
}};

}  // namespace

RunSummary summarise_run(const RunRecord& run, const std::string& file,
                         const FrontOptions& options) {
  const RunParameters& p = run.parameters;
  RunSummary row;
  row.id = p.id;
  row.kind = p.kind;
  row.file = file;
  row.confining_pressure = p.confining_pressure;
  row.piston_speed = p.piston_speed;
  row.piston_thickness = p.piston_thickness;
  row.piston_mass = p.piston_mass;
  row.initial_height = p.initial_height;
  if (!run.samples.empty()) {
    row.start_bottom_pressure = run.samples.front().bottom_wall_pressure;
    row.start_piston_pressure = run.samples.front().piston_pressure;
  }
  if (p.kind == "compression") {
    const CompressionResult c = analyze_compression(run, options);
    row.wave_speed = c.wave_speed;
    row.wave_speed_sd = c.wave_speed_sd;
    row.front_samples = static_cast<double>(c.front_time.size());
    row.stable_pressure = c.stable_pressure;
    row.stable_pressure_sd = c.stable_pressure_sd;
    row.induced_pressure = c.induced_pressure;
    row.stable_horizontal_stress = c.stable_horizontal_stress;
    row.induced_horizontal_stress = c.induced_horizontal_stress;
  } else {
    const PulseResult r = analyze_pulse(run);
    row.peak_arrived = r.arrived;
    row.travel_distance = r.travel_distance;
    row.peak_speed = r.peak_speed;
    row.impactor_energy_per_area = r.impactor_energy_per_area;
    row.impactor_momentum_per_area = r.impactor_momentum_per_area;
    row.loss_vs_grains = r.loss_vs_grains;
    row.loss_vs_impactor = r.loss_vs_impactor;
  }
  return row;
}

void write_summary_csv(const std::string& path, const std::vector<RunSummary>& rows,
                       const Provenance& provenance) {
  const std::filesystem::path parent = std::filesystem::path(path).parent_path();
  if (!parent.empty()) std::filesystem::create_directories(parent);
  std::ofstream out(path);
  if (!out) throw InputError(path + ": cannot open for writing");
  out << "# " << provenance_banner(provenance) << "\n# command: " << provenance.command_line
      << "\n# columns: see dem/experiments/include/impact/dem/experiments/summary.hpp\n";
  out << "id,kind";
  for (const auto& [name, field] : kNumbers) out << "," << name;
  out << ",peak_arrived,file\n";
  out.precision(10);
  for (const RunSummary& row : rows) {
    out << row.id << "," << row.kind;
    for (const auto& [name, field] : kNumbers) {
      out << ",";
      if (std::isfinite(row.*field)) out << row.*field;
    }
    out << "," << (row.kind == "pulse" ? (row.peak_arrived ? "1" : "0") : "") << "," << row.file
        << "\n";
  }
  if (!out) throw InputError(path + ": write failed");
}

std::vector<RunSummary> read_summary_csv(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path + ": no such file");
  std::vector<RunSummary> rows;
  std::string line;
  std::vector<std::string> header;
  std::size_t number = 0;
  while (std::getline(in, line)) {
    ++number;
    if (line.empty() || line[0] == '#') continue;
    const std::vector<std::string> cells = split_csv_line(line);
    if (header.empty()) {
      header = cells;
      continue;
    }
    if (cells.size() != header.size()) {
      throw InputError(path + ":" + std::to_string(number) + ": expected " +
                       std::to_string(header.size()) + " columns, got " +
                       std::to_string(cells.size()));
    }
    RunSummary row;
    for (std::size_t c = 0; c < header.size(); ++c) {
      const std::string& name = header[c];
      const std::string& cell = cells[c];
      if (name == "id") {
        row.id = cell;
      } else if (name == "kind") {
        row.kind = cell;
      } else if (name == "file") {
        row.file = cell;
      } else if (name == "peak_arrived") {
        row.peak_arrived = cell == "1";
      } else {
        for (const auto& [field_name, field] : kNumbers) {
          if (name != field_name) continue;
          try {
            row.*field = cell.empty() ? NAN : std::stod(cell);
          } catch (const std::exception&) {
            throw InputError(path + ":" + std::to_string(number) + ": column " + name +
                             " is not a number: '" + cell + "'");
          }
        }
      }
    }
    rows.push_back(row);
  }
  return rows;
}

}  // namespace impact::dem::experiments
