#include "impact/dem/experiments/experiment.hpp"

#include <chrono>
#include <cmath>
#include <filesystem>
#include <optional>

#include "impact/dem/checkpoint.hpp"
#include "impact/support/error.hpp"

namespace impact::dem::experiments {

ExperimentKind parse_kind(const std::string& text) {
  if (text == "compression") return ExperimentKind::kCompression;
  if (text == "pulse") return ExperimentKind::kPulse;
  throw InputError("unknown experiment kind '" + text + "' (expected compression or pulse)");
}

std::string to_string(ExperimentKind kind) {
  return kind == ExperimentKind::kCompression ? "compression" : "pulse";
}

RunParameters run_parameters(const ExperimentSpec& spec, const std::string& sample,
                             const System& system, const SimulationParams& params) {
  RunParameters p;
  p.id = spec.id;
  p.kind = to_string(spec.kind);
  p.sample = sample;
  const Box& box = system.box;
  Piston piston = system.piston;
  if (spec.piston_thickness > 0.0) piston.thickness = spec.piston_thickness;
  p.confining_pressure = -piston.applied_force / box.area();
  p.piston_speed = spec.piston_speed;
  p.piston_thickness = piston.thickness;
  p.piston_density = piston.density;
  p.piston_mass = piston.mass(box);
  p.box_area = box.area();
  p.sphere_count = static_cast<double>(system.spheres.size());
  p.time_step = spec.time_step;
  p.restitution = spec.restitution;
  p.reference_speed = params.contact.reference_speed;
  p.friction = params.contact.friction;
  p.tangential_stiffness_ratio = params.contact.tangential_stiffness_ratio;
  p.youngs_modulus = params.material.youngs_modulus;
  p.poisson_ratio = params.material.poisson_ratio;
  p.grain_density = params.material.density;
  p.duration = spec.duration;
  p.sample_interval = spec.sample_interval;
  p.start_time = system.time;
  p.slice_thickness = spec.slice_thickness;
  p.initial_height = piston.y;
  return p;
}

void validate_experiment(const ExperimentSpec& spec) {
  require(spec.piston_speed > 0.0 && std::isfinite(spec.piston_speed),
          "piston speed must be positive (it is applied downwards), got " +
              describe(spec.piston_speed));
  require(spec.piston_thickness >= 0.0, "piston thickness must be >= 0 (0: the sample's)");
  require(spec.duration > 0.0, "run duration must be positive");
  require(spec.sample_interval > 0.0, "sample interval must be positive");
  require(spec.time_step > 0.0 && spec.time_step <= spec.sample_interval,
          "time step must be positive and at most the sample interval");
  require(spec.restitution > 0.0 && spec.restitution <= 1.0, "restitution must lie in (0, 1]");
}

RunRecord run_experiment(const std::string& sample, const ExperimentSpec& spec,
                         const std::string& output, const Provenance& provenance,
                         const std::function<void(const Progress&)>& progress) {
  validate_experiment(spec);
  const std::string partial = output + ".partial";
  const std::string state = output + ".state.h5";
  const auto steps_per_sample =
      std::max<std::int64_t>(1, std::llround(spec.sample_interval / spec.time_step));
  const auto total_samples =
      static_cast<std::size_t>(std::llround(spec.duration / spec.sample_interval));

  RunRecord record;
  std::optional<Simulation> sim;
  if (std::filesystem::exists(partial) && std::filesystem::exists(state)) {
    record = read_run(partial);
    Simulation restored = load_checkpoint(state, spec.threads);
    if (!record.samples.empty() &&
        std::abs(restored.time() - record.samples.back().time) < 0.5 * spec.time_step) {
      sim.emplace(std::move(restored));
    } else {
      record = RunRecord{};
    }
  }
  if (!sim) {
    Simulation start = load_checkpoint(sample, spec.threads);
    require(start.piston().mode != PistonMode::kAbsent, sample + ": the sample has no piston");
    if (spec.piston_thickness > 0.0 && spec.piston_thickness != start.piston().thickness) {
      start.set_piston_slab(spec.piston_thickness, start.piston().density);
    }
    start.set_gravity(Vec3::Zero());
    start.set_drag(0.0);
    start.set_restitution(spec.restitution);
    start.set_time_step(spec.time_step);
    if (spec.kind == ExperimentKind::kCompression) {
      start.set_piston_velocity(-spec.piston_speed);
    } else {
      start.kick_piston(-spec.piston_speed);
    }
    record.parameters = run_parameters(spec, sample, start.system(), start.params());
    record.grid =
        SliceGrid::covering(start.piston().y, spec.slice_thickness, start.system().box.area());
    record.samples.push_back(measure(start, record.grid));
    sim.emplace(std::move(start));
  }

  using Clock = std::chrono::steady_clock;
  const auto began = Clock::now();
  auto last_report = began, last_checkpoint = began;
  const std::size_t first = record.samples.size();
  while (record.samples.size() <= total_samples) {
    sim->run(steps_per_sample);
    record.samples.push_back(measure(*sim, record.grid));
    const auto now = Clock::now();
    if (progress && now - last_report >= std::chrono::seconds(1)) {
      const double wall = std::chrono::duration<double>(now - began).count();
      const double done = static_cast<double>(record.samples.size() - first);
      const double left = static_cast<double>(total_samples + 1 - record.samples.size());
      Progress p;
      p.id = spec.id;
      p.simulated = sim->time() - record.parameters.start_time;
      p.duration = spec.duration;
      p.steps_per_second = done * static_cast<double>(steps_per_sample) / wall;
      p.eta_seconds = wall / done * left;
      progress(p);
      last_report = now;
    }
    const bool pause = spec.pause_after > 0 && record.samples.size() - first >= spec.pause_after &&
                       record.samples.size() <= total_samples;
    if (pause ||
        (spec.checkpoint_every > 0.0 &&
         std::chrono::duration<double>(now - last_checkpoint).count() >= spec.checkpoint_every)) {
      save_checkpoint(*sim, state + ".writing");
      std::filesystem::rename(state + ".writing", state);
      write_run(partial, record, provenance);
      last_checkpoint = now;
    }
    if (pause) return record;
  }
  record.complete = true;
  write_run(output, record, provenance);
  std::error_code ignored;
  std::filesystem::remove(partial, ignored);
  std::filesystem::remove(state, ignored);
  return record;
}

}  // namespace impact::dem::experiments
