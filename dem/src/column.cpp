#include "impact/dem/column.hpp"

#include <gsl/gsl_rng.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <sstream>

#include "impact/support/error.hpp"

namespace impact::dem {
namespace {

// Runs until the translational kinetic energy per sphere (grains and piston)
// is below the threshold (checked every 500 steps) or the stage's time limit;
// returns the time it took. Rotation is left out: drag acts on translation
// only, so a caged rattler keeps its spin for ever and a criterion counting
// it is never met (the paper-size preparation ran every stage to its limit).
double settle(Simulation& sim, const ColumnSpec& spec, double max_time) {
  const double start = sim.time();
  const double n = static_cast<double>(std::max<std::size_t>(sim.spheres().size(), 1));
  while (sim.time() - start < max_time) {
    sim.run(500);
    const double ke = (sim.kinetic_energy().translational + sim.piston_kinetic_energy()) / n;
    if (ke < spec.settled_energy && sim.time() - start > 0.01) break;
  }
  return sim.time() - start;
}

double top_of_grains(const Simulation& sim) {
  double top = 0.0;
  const Spheres& s = sim.spheres();
  for (std::size_t i = 0; i < s.size(); ++i) top = std::max(top, s.position[i].y() + s.radius[i]);
  return top;
}

}  // namespace

Simulation prepare_column(const ColumnSpec& spec, const SimulationParams& run_params,
                          const std::function<void(const std::string&)>& log) {
  require(spec.count > 0, "column needs at least one sphere");
  require(spec.diameter_min > 0.0 && spec.diameter_max >= spec.diameter_min,
          "column diameters must satisfy 0 < d_min <= d_max");
  require(spec.pressure >= 0.0, "confining pressure must be >= 0");
  auto say = [&](const std::string& line) {
    if (log) log(line);
  };

  std::unique_ptr<gsl_rng, decltype(&gsl_rng_free)> rng(gsl_rng_alloc(gsl_rng_mt19937),
                                                        &gsl_rng_free);
  gsl_rng_set(rng.get(), static_cast<unsigned long>(spec.seed));

  // Layers of nx x nz sites with spacing >= d_max, every other layer shifted
  // by half a site (a body-centred stacking, periodic in x and z), layer
  // spacing such that no two spheres can overlap.
  System sys;
  sys.box = spec.box;
  const double d_max = spec.diameter_max;
  const int nx = std::max(1, static_cast<int>(std::floor(spec.box.lx / d_max)));
  const int nz = std::max(1, static_cast<int>(std::floor(spec.box.lz / d_max)));
  const double ax = spec.box.lx / nx, az = spec.box.lz / nz;
  const double half_diag2 = 0.25 * (ax * ax + az * az);
  const double layer_gap =
      half_diag2 >= d_max * d_max ? 0.0 : std::sqrt(d_max * d_max - half_diag2) * 1.001;
  const double dy = std::max(layer_gap, 0.5 * d_max * 1.001);
  const double rho = run_params.material.density;
  const auto per_layer = static_cast<std::size_t>(nx) * nz;
  for (std::size_t k = 0; k < spec.count; ++k) {
    const auto layer = static_cast<int>(k / per_layer);
    const auto in_layer = static_cast<int>(k % per_layer);
    const double shift = (layer % 2) * 0.5;
    const Vec3 x((in_layer % nx + 0.25 + shift) * ax, 0.5 * d_max * 1.001 + layer * dy,
                 (in_layer / nx + 0.25 + shift) * az);
    const double d =
        spec.diameter_min + (spec.diameter_max - spec.diameter_min) * gsl_rng_uniform(rng.get());
    Vec3 v;
    for (int a = 0; a < 3; ++a) {
      v[a] = spec.initial_speed * (2.0 * gsl_rng_uniform(rng.get()) - 1.0);
    }
    sys.spheres.add(x, 0.5 * d, rho, v);
  }
  sys.piston.thickness = spec.piston_thickness;
  sys.piston.density = spec.piston_density;

  SimulationParams settle_params = run_params;
  settle_params.time_step = spec.settle_time_step;
  settle_params.gravity = Vec3(0.0, -spec.settle_gravity, 0.0);
  settle_params.contact.restitution = spec.settle_restitution;
  settle_params.drag = 0.0;
  // Falling spheres hit the bed at up to sqrt(2 g h); check dt at that speed.
  const double height = (static_cast<double>(spec.count) / per_layer + 1.0) * dy;
  settle_params.collision_speed =
      std::max(run_params.collision_speed, std::sqrt(2.0 * spec.settle_gravity * height));
  settle_params.min_steps_per_collision = std::min(run_params.min_steps_per_collision, 10.0);
  Simulation sim(std::move(sys), settle_params);

  std::ostringstream line;
  const double t1 = settle(sim, spec, spec.max_fall_time);
  line << "stage 1 (gravity settling): " << t1 << " s, top of grains " << top_of_grains(sim)
       << " m";
  say(line.str());

  // Stage 2: piston laid on the grains, free under gravity.
  sim.place_piston(top_of_grains(sim) + 1e-4);
  sim.set_piston_free(0.0);
  const double t2 = settle(sim, spec, spec.max_stage_time);
  line.str("");
  line << "stage 2 (piston on the grains): " << t2 << " s, piston at " << sim.piston().y << " m";
  say(line.str());

  // Stage 3: gravity off, the column's weight on the piston instead.
  double weight = sim.piston().mass(sim.system().box);
  for (const double m : sim.spheres().mass) weight += m;
  weight *= spec.settle_gravity;
  sim.set_gravity(Vec3::Zero());
  sim.set_piston_free(-weight);
  sim.set_drag(spec.settle_drag);
  const double t3 = settle(sim, spec, spec.max_stage_time);
  line.str("");
  line << "stage 3 (weight " << weight << " N on the piston, no gravity): " << t3 << " s";
  say(line.str());

  // Stage 4: the target pressure, with drag.
  const double target = spec.pressure * sim.system().box.area();
  double force = weight;
  while (force > target) {
    force = std::max(target, 0.1 * force);
    sim.set_piston_free(-force);
    const double t4 = settle(sim, spec, spec.max_stage_time);
    line.str("");
    line << "stage 4 (piston force " << force << " N): " << t4 << " s, bottom wall "
         << -sim.bottom_wall_force().y() << " N, piston at " << sim.piston().y << " m";
    say(line.str());
  }

  sim.set_drag(run_params.drag);
  sim.set_restitution(run_params.contact.restitution);
  sim.set_time_step(run_params.time_step);
  sim.set_collision_check(run_params.collision_speed, run_params.min_steps_per_collision);
  sim.set_gravity(run_params.gravity);
  return sim;
}

}  // namespace impact::dem
