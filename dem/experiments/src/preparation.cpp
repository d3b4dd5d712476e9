#include "impact/dem/experiments/preparation.hpp"

#include <H5Cpp.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <optional>
#include <sstream>

#include "impact/dem/checkpoint.hpp"
#include "impact/support/error.hpp"
#include "impact/support/hdf5_io.hpp"

namespace impact::dem::experiments {
namespace {

std::string format_pressure(double pressure) {
  std::ostringstream out;
  out << pressure;
  return out.str();
}

// The weight pressure of the column and piston under settle gravity.
double weight_pressure(const PreparationSpec& spec) {
  const ColumnSpec& c = spec.column;
  const double a = c.diameter_min, b = c.diameter_max;
  const double mean_d3 = b > a ? (std::pow(b, 4) - std::pow(a, 4)) / (4.0 * (b - a)) : a * a * a;
  const double grains =
      static_cast<double>(c.count) * spec.run.material.density * M_PI / 6.0 * mean_d3;
  const double piston = c.box.area() * c.piston_thickness * c.piston_density;
  return (grains + piston) * c.settle_gravity / c.box.area();
}

// Settling outcome, kept as root attributes of a checkpoint file (the
// engine's reader ignores them).
constexpr std::array<std::pair<const char*, double SettleResult::*>, 4> kSettleFields{{
    {"settle_time_s", &SettleResult::time},
    {"settle_kinetic_energy_per_sphere_j", &SettleResult::kinetic_energy_per_sphere},
    {"settle_bottom_deviation", &SettleResult::bottom_deviation},
    {"settle_piston_deviation", &SettleResult::piston_deviation},
}};

void write_settling(const std::string& path, const SettleResult& result) {
  H5::H5File file(path, H5F_ACC_RDWR);
  H5::Group root = file.openGroup("/");
  hdf5::write_number_attribute(root, "settled", result.settled ? 1.0 : 0.0);
  for (const auto& [name, field] : kSettleFields) {
    hdf5::write_number_attribute(root, name, result.*field);
  }
}

SettleResult read_settling(const std::string& path) {
  H5::H5File file = hdf5::open_for_reading(path);
  H5::Group root = file.openGroup("/");
  SettleResult result;
  if (!root.attrExists("settled")) {  // not written by prepare_samples: unknown
    for (const auto& [name, field] : kSettleFields) result.*field = NAN;
    return result;
  }
  result.settled = hdf5::read_number_attribute(root, "settled") != 0.0;
  for (const auto& [name, field] : kSettleFields) {
    result.*field = hdf5::read_number_attribute(root, name);
  }
  return result;
}

std::string chain_path(const std::string& dir, double pressure) {
  return (std::filesystem::path(dir) / ("chain_" + format_pressure(pressure) + "Pa.h5")).string();
}

PreparedSample describe_sample(const std::string& path, double pressure) {
  const Simulation sim = load_checkpoint(path, 1);
  const double area = sim.system().box.area();
  PreparedSample sample;
  sample.pressure = pressure;
  sample.path = path;
  sample.bottom_pressure = -sim.bottom_wall_force().y() / area;
  sample.piston_pressure = sim.piston_contact_force().y() / area;
  sample.deviation = std::max(std::abs(sample.bottom_pressure / pressure - 1.0),
                              std::abs(sample.piston_pressure / pressure - 1.0));
  sample.height = sim.piston().y;
  sample.filling_fraction = filling_fraction(sim);
  sample.settling = read_settling(path);
  sample.relaxed_kinetic_energy = (sim.kinetic_energy().total() + sim.piston_kinetic_energy()) /
                                  static_cast<double>(sim.spheres().size());
  return sample;
}

}  // namespace

std::string sample_path(const std::string& dir, double pressure) {
  return (std::filesystem::path(dir) / ("sample_" + format_pressure(pressure) + "Pa.h5")).string();
}

double filling_fraction(const Simulation& sim) {
  const Spheres& s = sim.spheres();
  double volume = 0.0;
  for (const double r : s.radius) volume += 4.0 / 3.0 * M_PI * r * r * r;
  const double height = sim.piston().mode != PistonMode::kAbsent ? sim.piston().y : 0.0;
  return height > 0.0 ? volume / (sim.system().box.area() * height) : 0.0;
}

std::vector<PreparedSample> prepare_samples(const PreparationSpec& spec, const std::string& dir,
                                            const Provenance& provenance,
                                            const std::function<void(const std::string&)>& log) {
  require(!spec.pressures.empty(), "preparation needs at least one confining pressure");
  for (const double p : spec.pressures) {
    require(p > 0.0 && std::isfinite(p),
            "confining pressures must be positive, got " + describe(p));
  }
  require(spec.relax_time >= 0.0, "relax time must be >= 0");
  auto say = [&](const std::string& line) {
    if (log) log(line);
  };
  auto time_step_for = [&](double pressure) {
    return pressure <= spec.time_step_pressure_limit ? spec.low_pressure_time_step
                                                     : spec.high_pressure_time_step;
  };
  std::filesystem::create_directories(dir);
  std::vector<double> targets = spec.pressures;
  std::sort(targets.begin(), targets.end(), std::greater<>());
  targets.erase(std::unique(targets.begin(), targets.end()), targets.end());

  // Resume from the lowest-pressure chain state already on disk, if any.
  std::size_t next = 0;
  std::optional<Simulation> chain;
  for (std::size_t i = targets.size(); i-- > 0;) {
    if (std::filesystem::is_regular_file(chain_path(dir, targets[i]))) {
      chain.emplace(load_checkpoint(chain_path(dir, targets[i]), spec.run.threads));
      next = i + 1;
      say("resuming the chain from " + chain_path(dir, targets[i]));
      break;
    }
  }
  if (!chain) {
    // Stages 1-3 (engine): settle under gravity, piston, weight on the piston.
    ColumnSpec column = spec.column;
    column.pressure = std::numeric_limits<double>::infinity();  // stop after stage 3
    column.settle_time_step = time_step_for(weight_pressure(spec));
    SimulationParams settle_params = spec.run;
    settle_params.contact.friction = spec.settle_friction;
    settle_params.gravity = Vec3::Zero();
    chain.emplace(prepare_column(column, settle_params, log));
    // prepare_column hands back run settings: settle again with ours.
    chain->set_restitution(column.settle_restitution);
    chain->set_drag(column.settle_drag);
  }
  Simulation& sim = *chain;
  const double area = sim.system().box.area();
  double force = -sim.piston().applied_force;
  if (next == 0) {
    sim.set_time_step(time_step_for(force / area));
    const SettleResult result = settle(sim, spec.criterion);
    std::ostringstream line;
    line << "stage 3 finished (weight " << force << " N, " << force / area
         << " Pa): " << (result.settled ? "settled" : "NOT settled") << " after " << result.time
         << " s";
    say(line.str());
  }

  for (std::size_t i = 0; i < targets.size(); ++i) {
    const double target = targets[i];
    if (i >= next) {
      const double target_force = target * area;
      SettleResult result;
      do {
        force = target_force > force ? target_force : std::max(target_force, 0.1 * force);
        sim.set_piston_free(-force);
        sim.set_time_step(time_step_for(force / area));
        result = settle(sim, spec.criterion);
        std::ostringstream line;
        line << "piston force " << force << " N (" << force / area
             << " Pa): " << (result.settled ? "settled" : "NOT settled") << " after " << result.time
             << " s, bottom-wall deviation " << result.bottom_deviation << ", piston deviation "
             << result.piston_deviation << ", kinetic energy/sphere "
             << result.kinetic_energy_per_sphere << " J";
        say(line.str());
      } while (force > target_force);
      save_checkpoint(sim, chain_path(dir, target));
      write_settling(chain_path(dir, target), result);
    }
    if (std::filesystem::is_regular_file(sample_path(dir, target))) continue;
    // Run parameters, the paper's 0.5 s wait, then save.
    const Simulation settled =
        i >= next ? sim : load_checkpoint(chain_path(dir, target), spec.run.threads);
    Simulation relaxed = settled;
    relaxed.set_friction(spec.run.contact.friction);
    relaxed.zero_velocities();  // the rattlers' spins and the last slow motions
    relaxed.set_drag(spec.run.drag);
    relaxed.set_restitution(spec.run.contact.restitution);
    // The wait runs at the preparation's time step for this pressure (the
    // paper's 2e-6 / 1e-6 s, which resolve its contacts), not the run's
    // 2e-7 s: nothing moves in it but residual creep, and it costs a tenth.
    const double relax_step = time_step_for(target);
    relaxed.set_time_step(relax_step);
    relaxed.run(static_cast<std::int64_t>(std::llround(spec.relax_time / relax_step)));
    relaxed.set_time_step(spec.run.time_step);
    const std::string path = sample_path(dir, target);
    save_checkpoint(relaxed, path + ".writing");
    write_settling(path + ".writing", read_settling(chain_path(dir, target)));
    std::filesystem::rename(path + ".writing", path);
    const PreparedSample sample = describe_sample(path, target);
    std::ostringstream line;
    line << "sample " << target << " Pa -> " << sample.path << ": bottom " << sample.bottom_pressure
         << " Pa, piston " << sample.piston_pressure << " Pa (deviation " << sample.deviation
         << "), height " << sample.height << " m, filling fraction " << sample.filling_fraction;
    say(line.str());
  }
  std::vector<PreparedSample> samples;
  for (const double target : targets)
    samples.push_back(describe_sample(sample_path(dir, target), target));

  std::ofstream csv(std::filesystem::path(dir) / "samples.csv");
  csv << "# " << provenance_banner(provenance) << "\n# command: " << provenance.command_line
      << "\npressure_pa,path,bottom_pressure_pa,piston_pressure_pa,deviation,height_m,"
         "filling_fraction,settled,settle_time_s,kinetic_energy_per_sphere_j,"
         "relaxed_kinetic_energy_per_sphere_j\n";
  csv.precision(10);
  for (const PreparedSample& s : samples) {
    csv << s.pressure << "," << std::filesystem::path(s.path).filename().string() << ","
        << s.bottom_pressure << "," << s.piston_pressure << "," << s.deviation << "," << s.height
        << "," << s.filling_fraction << "," << (s.settling.settled ? 1 : 0) << ","
        << s.settling.time << "," << s.settling.kinetic_energy_per_sphere << ","
        << s.relaxed_kinetic_energy << "\n";
  }
  if (!csv) throw InputError(dir + "/samples.csv: write failed");
  return samples;
}

}  // namespace impact::dem::experiments
