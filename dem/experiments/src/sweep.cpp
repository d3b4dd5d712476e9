#include "impact/dem/experiments/sweep.hpp"

#include <fcntl.h>
#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <ostream>
#include <set>
#include <sstream>

#include "impact/dem/experiments/calibration_writer.hpp"
#include "impact/dem/experiments/summary.hpp"
#include "impact/support/error.hpp"
#include "impact/support/toml_reader.hpp"

namespace impact::dem::experiments {
namespace {

// Refuses keys outside `allowed` (TableReader's own check cannot see the
// arrays read below).
void check_keys(const toml::table& table, const std::set<std::string>& allowed,
                const TableReader& reader) {
  for (const auto& [key, node] : table) {
    if (allowed.count(std::string(key.str())) == 0) {
      std::string list;
      for (const std::string& name : allowed) list += (list.empty() ? "" : ", ") + name;
      throw InputError(reader.where(key.str()) + ": unknown key (known: " + list + ")");
    }
  }
}

std::vector<double> number_array(const toml::table& table, const std::string& key,
                                 const TableReader& reader, bool required) {
  const toml::node* node = table.get(key);
  if (!node) {
    if (required) throw InputError(reader.where(key) + ": missing (an array of numbers)");
    return {};
  }
  const toml::array* array = node->as_array();
  if (!array || array->empty()) {
    throw InputError(reader.where(key) + ": expected a non-empty array of numbers");
  }
  std::vector<double> out;
  for (const toml::node& item : *array) {
    const std::optional<double> value = item.value<double>();
    if (!value) throw InputError(reader.where(key) + ": expected an array of numbers");
    out.push_back(*value);
  }
  return out;
}

const toml::table* sub_table(const toml::table& root, const char* name, const std::string& file) {
  const toml::node* node = root.get(name);
  if (!node) return nullptr;
  const toml::table* table = node->as_table();
  if (!table) throw InputError(file + ": '" + name + "' must be a table");
  return table;
}

template <class T>
void read_into(TableReader& reader, const char* key, T& target) {
  if (const std::optional<double> v = reader.optional_number(key)) target = static_cast<T>(*v);
}

std::string number_text(double value) {
  std::ostringstream out;
  out << value;
  return out.str();
}

std::string duration_text(double seconds) {
  if (!std::isfinite(seconds) || seconds < 0.0) return "?";
  const auto s = static_cast<long long>(std::llround(seconds));
  std::ostringstream out;
  if (s >= 3600)
    out << s / 3600 << "h" << std::setw(2) << std::setfill('0') << (s % 3600) / 60 << "m";
  else if (s >= 60)
    out << s / 60 << "m" << std::setw(2) << std::setfill('0') << s % 60 << "s";
  else
    out << s << "s";
  return out.str();
}

struct RunSettings {
  double sample_interval = 5e-5, slice_thickness = 0.05, checkpoint_every = 600.0;
  double peak_law_pressure = 10.0;
};

// [material], [run] and [preparation] into `prep`; returns the rest of [run].
RunSettings read_settings(const toml::table& root, const std::string& path, PreparationSpec& prep) {
  RunSettings settings;
  SimulationParams& run = prep.run;
  run.gravity = Vec3::Zero();
  if (const toml::table* m = sub_table(root, "material", path)) {
    TableReader r(*m, path, "material");
    check_keys(*m,
               {"youngs_modulus_pa", "poisson_ratio", "density_kg_m3", "friction",
                "tangential_stiffness_ratio", "reference_speed_m_s", "damping"},
               r);
    read_into(r, "youngs_modulus_pa", run.material.youngs_modulus);
    read_into(r, "poisson_ratio", run.material.poisson_ratio);
    read_into(r, "density_kg_m3", run.material.density);
    read_into(r, "friction", run.contact.friction);
    read_into(r, "tangential_stiffness_ratio", run.contact.tangential_stiffness_ratio);
    read_into(r, "reference_speed_m_s", run.contact.reference_speed);
    if (const std::optional<std::string> d = r.optional_string("damping")) {
      if (*d == "hertz-sqrt") {
        run.contact.damping = DampingModel::kHertzSqrt;
      } else if (*d == "tsuji") {
        run.contact.damping = DampingModel::kTsuji;
      } else {
        throw InputError(r.where("damping") + ": expected \"hertz-sqrt\" or \"tsuji\"");
      }
    }
  }
  if (const toml::table* t = sub_table(root, "run", path)) {
    TableReader r(*t, path, "run");
    check_keys(*t,
               {"time_step_s", "restitution", "sample_interval_s", "slice_thickness_m",
                "checkpoint_every_s", "peak_law_pressure_pa"},
               r);
    read_into(r, "time_step_s", run.time_step);
    read_into(r, "restitution", run.contact.restitution);
    read_into(r, "sample_interval_s", settings.sample_interval);
    read_into(r, "slice_thickness_m", settings.slice_thickness);
    read_into(r, "checkpoint_every_s", settings.checkpoint_every);
    read_into(r, "peak_law_pressure_pa", settings.peak_law_pressure);
  }
  if (const toml::table* p = sub_table(root, "preparation", path)) {
    TableReader r(*p, path, "preparation");
    check_keys(*p,
               {"count",
                "diameter_min_m",
                "diameter_max_m",
                "box_m",
                "piston_thickness_m",
                "piston_density_kg_m3",
                "seed",
                "initial_speed_m_s",
                "pressures_pa",
                "settle_friction",
                "settle_restitution",
                "settle_drag_kg_s",
                "low_pressure_time_step_s",
                "high_pressure_time_step_s",
                "kinetic_energy_per_sphere_j",
                "force_tolerance",
                "min_stage_time_s",
                "max_stage_time_s",
                "max_fall_time_s",
                "relax_time_s",
                "piston_drag_kg_s"},
               r);
    ColumnSpec& c = prep.column;
    read_into(r, "count", c.count);
    read_into(r, "diameter_min_m", c.diameter_min);
    read_into(r, "diameter_max_m", c.diameter_max);
    if (const std::optional<double> box = r.optional_number("box_m")) c.box.lx = c.box.lz = *box;
    read_into(r, "piston_thickness_m", c.piston_thickness);
    read_into(r, "piston_density_kg_m3", c.piston_density);
    read_into(r, "seed", c.seed);
    read_into(r, "initial_speed_m_s", c.initial_speed);
    read_into(r, "settle_friction", prep.settle_friction);
    read_into(r, "settle_restitution", c.settle_restitution);
    read_into(r, "settle_drag_kg_s", c.settle_drag);
    read_into(r, "low_pressure_time_step_s", prep.low_pressure_time_step);
    read_into(r, "high_pressure_time_step_s", prep.high_pressure_time_step);
    read_into(r, "kinetic_energy_per_sphere_j", prep.criterion.kinetic_energy_per_sphere);
    c.settled_energy = prep.criterion.kinetic_energy_per_sphere;
    read_into(r, "force_tolerance", prep.criterion.force_tolerance);
    read_into(r, "min_stage_time_s", prep.criterion.min_time);
    read_into(r, "max_stage_time_s", prep.criterion.max_time);
    c.max_stage_time = prep.criterion.max_time;
    read_into(r, "max_fall_time_s", c.max_fall_time);
    read_into(r, "relax_time_s", prep.relax_time);
    read_into(r, "piston_drag_kg_s", prep.criterion.piston_drag);
    const std::vector<double> pressures = number_array(*p, "pressures_pa", r, false);
    if (!pressures.empty()) prep.pressures = pressures;
  }

  return settings;
}

}  // namespace

Sweep load_sweep(const std::string& path) {
  const toml::table root = parse_toml_file(path);
  Sweep sweep;
  sweep.file = path;
  {
    TableReader top(root, path);
    check_keys(root, {"sweep", "preparation", "material", "run", "experiment"}, top);
  }
  const toml::table* head = sub_table(root, "sweep", path);
  require(head != nullptr, path + ": missing [sweep] table");
  TableReader s(*head, path, "sweep");
  check_keys(*head, {"id", "description", "samples_dir", "runs_dir", "summary", "calibration"}, s);
  sweep.id = s.required_string("id");
  sweep.description = s.optional_string("description").value_or("");
  sweep.samples_dir = s.required_string("samples_dir");
  sweep.runs_dir = s.required_string("runs_dir");
  sweep.summary_path = s.optional_string("summary").value_or(sweep.runs_dir + "/summary.csv");
  sweep.calibration_path = s.optional_string("calibration").value_or("");

  RunSettings settings = read_settings(root, path, sweep.preparation);
  const PreparationSpec& prep = sweep.preparation;
  const SimulationParams& run = prep.run;
  const double sample_interval = settings.sample_interval;
  const double slice_thickness = settings.slice_thickness;
  const double checkpoint_every = settings.checkpoint_every;
  sweep.peak_law_pressure = settings.peak_law_pressure;

  const toml::node* experiments = root.get("experiment");
  require(experiments && experiments->as_array(),
          path + ": needs at least one [[experiment]] table");
  std::set<std::string> seen;
  std::size_t index = 0;
  for (const toml::node& node : *experiments->as_array()) {
    const toml::table* table = node.as_table();
    require(table != nullptr, path + ": every [[experiment]] must be a table");
    TableReader r(*table, path, "experiment[" + std::to_string(index++) + "]");
    check_keys(*table, {"kind", "pressures_pa", "speeds_m_s", "piston_thickness_m", "duration_s"},
               r);
    const ExperimentKind kind = parse_kind(r.required_string("kind"));
    const std::vector<double> pressures = number_array(*table, "pressures_pa", r, true);
    const std::vector<double> speeds = number_array(*table, "speeds_m_s", r, true);
    std::vector<double> thicknesses = number_array(*table, "piston_thickness_m", r, false);
    if (thicknesses.empty()) thicknesses.push_back(0.0);
    const double duration = r.required_number("duration_s");
    for (const double pressure : pressures) {
      require(
          std::find(prep.pressures.begin(), prep.pressures.end(), pressure) != prep.pressures.end(),
          r.where("pressures_pa") + ": " + describe(pressure) +
              " Pa is not among [preparation] pressures_pa");
      for (const double speed : speeds) {
        for (const double thickness : thicknesses) {
          SweepRun item;
          item.pressure = pressure;
          ExperimentSpec& spec = item.spec;
          spec.kind = kind;
          spec.piston_speed = speed;
          spec.piston_thickness = thickness == prep.column.piston_thickness ? 0.0 : thickness;
          spec.duration = duration;
          spec.sample_interval = sample_interval;
          spec.slice_thickness = slice_thickness;
          spec.time_step = run.time_step;
          spec.restitution = run.contact.restitution;
          spec.checkpoint_every = checkpoint_every;
          spec.id = to_string(kind) + "_P" + number_text(pressure) + "_v" + number_text(speed);
          if (spec.piston_thickness > 0.0) spec.id += "_h" + number_text(spec.piston_thickness);
          if (seen.insert(spec.id).second) sweep.runs.push_back(item);
        }
      }
    }
  }
  return sweep;
}

PreparationSpec load_preparation(const std::string& path) {
  const toml::table root = parse_toml_file(path);
  PreparationSpec prep;
  read_settings(root, path, prep);
  return prep;
}

std::string run_path(const Sweep& sweep, const SweepRun& run) {
  return (std::filesystem::path(sweep.runs_dir) / (run.spec.id + ".h5")).string();
}

namespace {

std::string claim_path(const Sweep& sweep, const SweepRun& run) {
  return run_path(sweep, run) + ".claim";
}

// Creates the run's claim file if no one has; true if this process now owns
// the run.
bool claim_run(const Sweep& sweep, const SweepRun& run) {
  std::filesystem::create_directories(sweep.runs_dir);
  const std::string path = claim_path(sweep, run);
  const int fd = ::open(path.c_str(), O_CREAT | O_EXCL | O_WRONLY, 0644);
  if (fd < 0) {
    if (errno == EEXIST) return false;
    throw InputError("cannot create the claim file " + path + ": " + std::strerror(errno));
  }
  const std::string pid = std::to_string(::getpid()) + "\n";
  const bool written = ::write(fd, pid.data(), pid.size()) == static_cast<ssize_t>(pid.size());
  ::close(fd);
  if (!written) throw InputError("cannot write the claim file " + path);
  return true;
}

}  // namespace

bool prepare_sweep_samples(const Sweep& sweep, int threads, const Provenance& provenance,
                           std::ostream& log) {
  bool missing = false;
  for (const double p : sweep.preparation.pressures) {
    if (!std::filesystem::is_regular_file(sample_path(sweep.samples_dir, p))) missing = true;
  }
  if (!missing) return false;
  PreparationSpec prep = sweep.preparation;
  prep.run.threads = threads;
  prepare_samples(prep, sweep.samples_dir, provenance, [&](const std::string& line) {
    log << "prepare: " << line << "\n" << std::flush;
  });
  return true;
}

std::size_t clear_claims(const Sweep& sweep) {
  std::size_t removed = 0;
  for (const SweepRun& run : sweep.runs) {
    const std::string path = claim_path(sweep, run);
    // A claim holds its worker's process id: one whose process still runs
    // (another sweep on the same runs) is live and kept.
    std::ifstream in(path);
    if (!in) continue;
    long pid = 0;
    if (in >> pid && pid > 0 && ::kill(static_cast<pid_t>(pid), 0) == 0) continue;
    in.close();
    if (std::filesystem::remove(path)) ++removed;
  }
  return removed;
}

void write_sweep_outputs(const Sweep& sweep, const Provenance& provenance, std::ostream& log) {
  std::vector<RunSummary> rows;
  for (const SweepRun& run : sweep.runs) {
    const std::string file = run_path(sweep, run);
    if (!is_complete_run(file)) continue;
    rows.push_back(summarise_run(read_run(file), std::filesystem::path(file).filename().string()));
  }
  write_summary_csv(sweep.summary_path, rows, provenance);
  log << "wrote " << sweep.summary_path << " (" << rows.size() << " runs)\n";
  if (!sweep.calibration_path.empty() && rows.size() == sweep.runs.size()) {
    CalibrationOptions calibration;
    calibration.id = sweep.id;
    calibration.description = sweep.description;
    calibration.source =
        sweep.summary_path + " (runs in " + sweep.runs_dir + ", sweep " + sweep.file + ")";
    calibration.peak_law_pressure = sweep.peak_law_pressure;
    scaling::write_calibration(sweep.calibration_path,
                               to_calibration(fit_study(rows, calibration), calibration));
    log << "wrote " << sweep.calibration_path << "\n";
  }
}

std::size_t run_sweep(const Sweep& sweep, const SweepOptions& options, const Provenance& provenance,
                      std::ostream& log) {
  std::vector<const SweepRun*> todo;
  for (const SweepRun& run : sweep.runs) {
    if (!is_complete_run(run_path(sweep, run))) todo.push_back(&run);
  }
  bool samples_missing = false;
  for (const double p : sweep.preparation.pressures) {
    if (!std::filesystem::is_regular_file(sample_path(sweep.samples_dir, p)))
      samples_missing = true;
  }
  const std::string who = options.worker ? "worker " + std::to_string(::getpid()) + ": " : "";
  log << who << sweep.id << ": " << sweep.runs.size() << " runs, "
      << sweep.runs.size() - todo.size() << " done, " << todo.size() << " to run; samples "
      << (samples_missing ? "to prepare" : "prepared") << " in " << sweep.samples_dir << "\n";
  if (options.dry_run) {
    for (const SweepRun* run : todo) log << "  would run " << run->spec.id << "\n";
    return 0;
  }
  // A worker never prepares (the chain is one process's job): it runs what
  // has a sample and leaves the rest, so workers can start on the samples
  // that a running preparation has finished.
  if (!options.worker) prepare_sweep_samples(sweep, options.threads, provenance, log);
  std::size_t unprepared = 0;
  // Remaining simulated steps, for the sweep's ETA.
  auto steps_of = [](const SweepRun& run) { return run.spec.duration / run.spec.time_step; };
  double steps_left = 0.0;
  for (const SweepRun* run : todo) steps_left += steps_of(*run);
  std::size_t done = 0;
  const std::size_t limit = options.max_runs > 0 ? options.max_runs : todo.size();
  for (std::size_t r = 0; r < todo.size() && done < limit; ++r) {
    const SweepRun& run = *todo[r];
    // A run another worker has finished (and unclaimed) since the list was
    // made is complete by the time its claim is gone: check after claiming.
    if (options.worker &&
        !std::filesystem::is_regular_file(sample_path(sweep.samples_dir, run.pressure))) {
      ++unprepared;
      steps_left -= steps_of(run);
      continue;
    }
    if (options.worker && !claim_run(sweep, run)) {
      steps_left -= steps_of(run);
      continue;
    }
    if (options.worker && is_complete_run(run_path(sweep, run))) {
      std::filesystem::remove(claim_path(sweep, run));  // ours, just made: nothing to do
      steps_left -= steps_of(run);
      continue;
    }
    ExperimentSpec spec = run.spec;
    spec.threads = options.threads;
    const auto began = std::chrono::steady_clock::now();
    auto last_line = began;
    std::ostringstream label;
    label << who << "[" << r + 1 << "/" << todo.size() << "] " << spec.id;
    run_experiment(sample_path(sweep.samples_dir, run.pressure), spec, run_path(sweep, run),
                   provenance, [&](const Progress& p) {
                     const auto now = std::chrono::steady_clock::now();
                     if (options.worker && now - last_line < std::chrono::minutes(1)) return;
                     last_line = now;
                     // A worker's ETA is its share's upper bound: other workers take some.
                     const double sweep_eta =
                         p.eta_seconds + (steps_left - steps_of(run)) / p.steps_per_second;
                     // One write per line: workers share stderr.
                     std::ostringstream line;
                     line << (options.worker ? "" : "\r") << label.str() << "  t = " << std::fixed
                          << std::setprecision(4) << p.simulated << "/" << p.duration << " s  "
                          << std::setprecision(0) << p.steps_per_second << " steps/s  ETA run "
                          << duration_text(p.eta_seconds) << ", sweep " << duration_text(sweep_eta)
                          << (options.worker ? "\n" : "   ");
                     log << line.str() << std::flush;
                   });
    const double wall =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - began).count();
    std::ostringstream line;
    line << (options.worker ? "" : "\r") << label.str() << "  done in " << duration_text(wall)
         << " (" << std::setprecision(0) << std::fixed << steps_of(run) / wall << " steps/s)"
         << (options.worker ? "\n" : "                              \n");
    log << line.str() << std::flush;
    if (options.worker) std::filesystem::remove(claim_path(sweep, run));
    steps_left -= steps_of(run);
    ++done;
  }
  if (unprepared > 0) {
    log << who << "left " << unprepared << " runs whose sample is not prepared yet\n";
  }
  if (options.write_outputs && !options.worker) write_sweep_outputs(sweep, provenance, log);
  return done;
}

}  // namespace impact::dem::experiments
