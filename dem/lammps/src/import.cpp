#include "impact/dem/lammps/import.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "impact/dem/lammps/axes.hpp"
#include "impact/dem/lammps/export.hpp"
#include "impact/support/error.hpp"

namespace impact::dem::lammps {

namespace ex = impact::dem::experiments;

namespace {

nlohmann::json read_json(const std::string& path) {
  std::ifstream in(path);
  require(in.good(), "cannot read " + path + " (not an export-lammps folder?)");
  try {
    return nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception& e) {
    throw InputError(path + ": not valid JSON (" + e.what() + ")");
  }
}

ex::RunParameters parameters_from(const nlohmann::json& j, const std::string& path) {
  ex::RunParameters p;
  try {
    p.id = j.at("id").get<std::string>();
    p.kind = j.at("kind").get<std::string>();
    p.sample = j.at("sample").get<std::string>();
    p.confining_pressure = j.at("confining_pressure").get<double>();
    p.piston_speed = j.at("piston_speed").get<double>();
    p.piston_thickness = j.at("piston_thickness").get<double>();
    p.piston_density = j.at("piston_density").get<double>();
    p.piston_mass = j.at("piston_mass").get<double>();
    p.box_area = j.at("box_area").get<double>();
    p.sphere_count = j.at("sphere_count").get<double>();
    p.time_step = j.at("time_step").get<double>();
    p.restitution = j.at("restitution").get<double>();
    p.reference_speed = j.at("reference_speed").get<double>();
    p.friction = j.at("friction").get<double>();
    p.tangential_stiffness_ratio = j.at("tangential_stiffness_ratio").get<double>();
    p.youngs_modulus = j.at("youngs_modulus").get<double>();
    p.poisson_ratio = j.at("poisson_ratio").get<double>();
    p.grain_density = j.at("grain_density").get<double>();
    p.duration = j.at("duration").get<double>();
    p.sample_interval = j.at("sample_interval").get<double>();
    p.start_time = j.at("start_time").get<double>();
    p.slice_thickness = j.at("slice_thickness").get<double>();
    p.initial_height = j.at("initial_height").get<double>();
  } catch (const nlohmann::json::exception& e) {
    throw InputError(path + ": missing or bad run parameter (" + e.what() + ")");
  }
  return p;
}

// Non-comment lines of a LAMMPS fix output, as rows of numbers.
std::vector<std::vector<double>> numeric_rows(const std::string& path) {
  std::ifstream in(path);
  require(in.good(), "cannot read " + path + " (has lmp run in this folder?)");
  std::vector<std::vector<double>> rows;
  std::string line;
  std::size_t number = 0;
  while (std::getline(in, line)) {
    ++number;
    if (line.empty() || line[0] == '#') continue;
    std::istringstream fields(line);
    std::vector<double> row;
    std::string field;
    while (fields >> field) {
      try {
        std::size_t used = 0;
        row.push_back(std::stod(field, &used));
        if (used != field.size()) throw std::invalid_argument(field);
      } catch (const std::exception&) {
        throw InputError(path + ":" + std::to_string(number) + ": '" + field + "' is not a number");
      }
    }
    if (!row.empty()) rows.push_back(std::move(row));
  }
  return rows;
}

// fix ave/chunk columns after Chunk, Coord1, Ncount (export.cpp's order).
enum SliceColumn {
  kMass = 3,
  kMassVz,
  kKe,
  kErot,
  kSxx,
  kSyy,
  kSzz,
  kSxy,
  kSxz,
  kSyz,
  kWzx,
  kWzy,
  kWzz,
  kSliceColumns
};

struct SliceBlock {
  std::vector<std::vector<double>> rows;
};

std::map<long long, SliceBlock> read_slices(const std::string& path) {
  const auto rows = numeric_rows(path);
  std::map<long long, SliceBlock> blocks;
  for (std::size_t r = 0; r < rows.size();) {
    require(rows[r].size() == 3, path +
                                     ": expected a 'Timestep Number-of-chunks Total-count' "
                                     "line, found " +
                                     std::to_string(rows[r].size()) + " values");
    const auto step = static_cast<long long>(std::llround(rows[r][0]));
    const auto chunks = static_cast<std::size_t>(std::llround(rows[r][1]));
    require(r + chunks < rows.size() + 1 && r + 1 + chunks <= rows.size(),
            path + ": the block of step " + std::to_string(step) + " is cut short");
    SliceBlock block;
    for (std::size_t c = 0; c < chunks; ++c) {
      const auto& row = rows[r + 1 + c];
      require(row.size() == kSliceColumns, path + ": step " + std::to_string(step) + ": expected " +
                                               std::to_string(kSliceColumns) +
                                               " columns per slice, found " +
                                               std::to_string(row.size()));
      block.rows.push_back(row);
    }
    blocks[step] = std::move(block);
    r += 1 + chunks;
  }
  return blocks;
}

std::string lammps_version(const std::string& log_path) {
  std::ifstream in(log_path);
  std::string line;
  while (std::getline(in, line)) {
    const auto open = line.find("LAMMPS (");
    if (open != std::string::npos) {
      const auto close = line.find(')', open);
      return line.substr(open + 8,
                         close == std::string::npos ? std::string::npos : close - open - 8);
    }
  }
  return "unknown";
}

}  // namespace

LammpsTiming read_lammps_timing(const std::string& log_path) {
  std::ifstream in(log_path);
  require(in.good(), "cannot read " + log_path);
  std::string line;
  LammpsTiming t;
  bool found = false;
  while (std::getline(in, line)) {
    if (line.rfind("Loop time of ", 0) != 0) continue;
    std::istringstream f(line.substr(13));
    std::string on, procs_word, for_word, steps_word, with_word;
    if (f >> t.loop_seconds >> on >> t.procs >> procs_word >> for_word >> t.steps >> steps_word >>
        with_word >> t.atoms) {
      found = true;
    }
  }
  require(found, log_path + ": no 'Loop time of ...' line (the LAMMPS run did not finish)");
  const double grains = static_cast<double>(std::max<long long>(1, t.atoms - 1));
  t.ns_per_particle_step =
      t.steps > 0 ? 1e9 * t.loop_seconds / (static_cast<double>(t.steps) * grains) : 0.0;
  return t;
}

ImportResult import_lammps(const std::string& directory) {
  const std::filesystem::path dir(directory);
  const std::string meta_path = (dir / ExportFiles::kMetadata).string();
  const nlohmann::json meta = read_json(meta_path);
  ImportResult result;
  ex::RunRecord& record = result.record;
  try {
    record.parameters = parameters_from(meta.at("parameters"), meta_path);
    record.grid.thickness = meta.at("grid").at("thickness").get<double>();
    record.grid.count = meta.at("grid").at("count").get<std::size_t>();
    record.grid.area = meta.at("grid").at("area").get<double>();
    result.expected_samples =
        static_cast<std::size_t>(meta.at("steps").get<long long>() /
                                 meta.at("steps_per_sample").get<long long>()) +
        1;
  } catch (const nlohmann::json::exception& e) {
    throw InputError(meta_path + ": missing or bad field (" + e.what() + ")");
  }
  const ex::RunParameters& p = record.parameters;
  const ex::SliceGrid& grid = record.grid;
  require(grid.count > 0 && grid.thickness > 0.0 && grid.area > 0.0,
          meta_path + ": bad slice grid");

  const std::string slices_path = (dir / ExportFiles::kSlices).string();
  const std::string globals_path = (dir / ExportFiles::kGlobals).string();
  const auto slices = read_slices(slices_path);
  const auto globals = numeric_rows(globals_path);
  for (const auto& g : globals) {
    require(g.size() == 6, globals_path +
                               ": expected 6 columns (step, piston z, vz, ke, bottom "
                               "force, piston force), found " +
                               std::to_string(g.size()));
    const auto step = static_cast<long long>(std::llround(g[0]));
    const auto it = slices.find(step);
    if (it == slices.end()) continue;  // the slices of a run cut short
    ex::Sample s;
    s.time = p.start_time + static_cast<double>(step) * p.time_step;
    s.piston_y = g[1];
    s.piston_velocity = g[2];
    s.piston_kinetic_energy = g[3];
    s.bottom_wall_pressure = -g[4] / grid.area;
    s.piston_pressure = g[5] / grid.area;
    const std::size_t n = grid.count;
    s.kinetic_translational.assign(n, 0.0);
    s.kinetic_rotational.assign(n, 0.0);
    s.mean_vertical_velocity.assign(n, 0.0);
    s.sphere_count.assign(n, 0.0);
    std::vector<double> mass(n, 0.0);
    std::vector<Tensor> sums(n, Tensor::Zero());  // sum f (x) l, LAMMPS frame
    for (const auto& row : it->second.rows) {
      // Coord1 is the slice's centre; rows beyond the grid (LAMMPS may add
      // one bin at the upper bound) fold into the top slice, as
      // SliceGrid::index clamps.
      const std::size_t k = grid.index(row[1]);
      s.sphere_count[k] += row[2];
      mass[k] += row[kMass];
      s.mean_vertical_velocity[k] += row[kMassVz];
      s.kinetic_translational[k] += row[kKe];
      s.kinetic_rotational[k] += row[kErot];
      Tensor w;  // -S: the pair virial, compression positive
      w << -row[kSxx], -row[kSxy], -row[kSxz], -row[kSxy], -row[kSyy], -row[kSyz], -row[kSxz],
          -row[kSyz], -row[kSzz];
      // wall contacts: (f (x) l)_{aZ} = F_a l_Z
      w(0, 2) += row[kWzx];
      w(1, 2) += row[kWzy];
      w(2, 2) += row[kWzz];
      sums[k] += w;
    }
    s.stress.assign(n, ex::Tensor::Zero());
    Tensor total = Tensor::Zero();
    for (std::size_t k = 0; k < n; ++k) {
      if (mass[k] > 0.0) s.mean_vertical_velocity[k] /= mass[k];
      total += sums[k];
      const double volume = grid.volume(k, s.piston_y);
      if (volume > 0.0) s.stress[k] = tensor_from_lammps(sums[k] / volume);
    }
    const double container = grid.area * s.piston_y;
    if (container > 0.0) s.container_stress = tensor_from_lammps(total / container);
    record.samples.push_back(std::move(s));
  }
  require(!record.samples.empty(), slices_path + " and " + globals_path + " share no sample");
  record.complete = record.samples.size() == result.expected_samples;
  const std::string log_path = (dir / ExportFiles::kLog).string();
  if (std::filesystem::exists(log_path)) {
    result.lammps_version = lammps_version(log_path);
    if (record.complete) result.timing = read_lammps_timing(log_path);
  }
  return result;
}

namespace {

// Provenance inputs become HDF5 attributes: one per name.
void add_input(Provenance& provenance, const std::string& name, const std::string& value) {
  for (const auto& input : provenance.inputs) {
    if (input.first == name) return;
  }
  provenance.inputs.emplace_back(name, value);
}

}  // namespace

ImportResult import_lammps_run(const std::string& directory, const std::string& output,
                               Provenance provenance) {
  ImportResult result = import_lammps(directory);
  const std::filesystem::path dir(directory);
  const nlohmann::json meta = read_json((dir / ExportFiles::kMetadata).string());
  add_input(provenance, "engine", "LAMMPS " + result.lammps_version);
  add_input(provenance, "lammps_input", (dir / ExportFiles::kInput).string());
  add_input(provenance, "lammps_data", (dir / ExportFiles::kData).string());
  add_input(provenance, "lammps_log", (dir / ExportFiles::kLog).string());
  add_input(provenance, "sample", result.record.parameters.sample);
  if (meta.contains("provenance")) {
    const auto& e = meta["provenance"];
    add_input(provenance, "exported_by",
              e.value("command_line", std::string()) + " (impact " +
                  e.value("tool_version", std::string()) + ", commit " +
                  e.value("git_commit", std::string()) + ")");
  }
  const std::filesystem::path parent = std::filesystem::path(output).parent_path();
  if (!parent.empty()) std::filesystem::create_directories(parent);
  experiments::write_run(output, result.record, provenance);
  return result;
}

}  // namespace impact::dem::lammps
