#include "impact/dem/lammps/export.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "impact/dem/checkpoint.hpp"
#include "impact/dem/lammps/axes.hpp"
#include "impact/support/error.hpp"

namespace impact::dem::lammps {

namespace ex = impact::dem::experiments;

void parse_tile(const std::string& text, int& tile_x, int& tile_z) {
  int x = 0, z = 0;
  char comma = 0, extra = 0;
  std::istringstream in(text);
  if (!(in >> x >> comma >> z) || comma != ',' || (in >> extra) || x < 1 || z < 1) {
    throw InputError("--tile expects two positive integers NX,NZ (e.g. 4,3), got '" + text + "'");
  }
  tile_x = x;
  tile_z = z;
}

namespace {

// Full precision for every number LAMMPS reads back.
std::string num(double v) {
  char buffer[40];
  std::snprintf(buffer, sizeof buffer, "%.17g", v);
  return buffer;
}

// Four digits, for comments.
std::string brief(double v) {
  char buffer[40];
  std::snprintf(buffer, sizeof buffer, "%.4g", v);
  return buffer;
}

void validate(const ExportSpec& spec) {
  const ex::ExperimentSpec& e = spec.experiment;
  ex::validate_experiment(e);
  require(e.slice_thickness > 0.0, "slice thickness must be positive");
  require(spec.tile_x >= 1 && spec.tile_z >= 1, "tile counts must be at least 1");
  require(spec.radius_types >= 1 && spec.radius_types <= 64,
          "radius types must lie in 1 ... 64, got " + std::to_string(spec.radius_types));
}

// The sample repeated tile_x x tile_z times horizontally; the piston covers
// the new box, its applied force scaled with the area (same pressure).
System tiled(const System& in, int tile_x, int tile_z) {
  if (tile_x == 1 && tile_z == 1) return in;
  System out;
  out.box.lx = in.box.lx * tile_x;
  out.box.lz = in.box.lz * tile_z;
  out.piston = in.piston;
  out.piston.applied_force = in.piston.applied_force * tile_x * tile_z;
  out.time = in.time;
  out.step = in.step;
  const Spheres& s = in.spheres;
  for (int ix = 0; ix < tile_x; ++ix) {
    for (int iz = 0; iz < tile_z; ++iz) {
      const Vec3 shift(in.box.lx * ix, 0.0, in.box.lz * iz);
      for (std::size_t i = 0; i < s.size(); ++i) {
        Vec3 x = s.position[i];
        x.x() = wrap_periodic(x.x(), in.box.lx);
        x.z() = wrap_periodic(x.z(), in.box.lz);
        out.spheres.position.push_back(x + shift);
        out.spheres.velocity.push_back(s.velocity[i]);
        out.spheres.spin.push_back(s.spin[i]);
        out.spheres.force.push_back(s.force[i]);
        out.spheres.torque.push_back(s.torque[i]);
        out.spheres.radius.push_back(s.radius[i]);
        out.spheres.mass.push_back(s.mass[i]);
        out.spheres.inertia.push_back(s.inertia[i]);
      }
    }
  }
  return out;
}

// The engine's own time-step check (docs/dem-engine.md, Validation): the
// shortest Hertz collision resolved in min_steps_per_collision steps.
void check_time_step(const System& system, const SimulationParams& params, double dt,
                     double piston_speed) {
  const Spheres& s = system.spheres;
  double speed = std::max(params.collision_speed, piston_speed);
  for (const Vec3& v : s.velocity) speed = std::max(speed, 2.0 * v.norm());
  double t_c = INFINITY;
  for (std::size_t i = 0; i < s.size(); ++i) {
    t_c = std::min(t_c,
                   hertz_contact_time(0.5 * s.mass[i], 0.5 * s.radius[i], params.material, speed));
  }
  require(t_c / dt >= params.min_steps_per_collision,
          "time step " + describe(dt) +
              " s resolves the shortest Hertz collision (t_c = " + describe(t_c) + " s at " +
              describe(speed) + " m/s) in fewer than " + describe(params.min_steps_per_collision) +
              " steps: use dt <= " + describe(t_c / params.min_steps_per_collision) + " s");
}

nlohmann::json parameters_json(const ex::RunParameters& p) {
  return {{"id", p.id},
          {"kind", p.kind},
          {"sample", p.sample},
          {"confining_pressure", p.confining_pressure},
          {"piston_speed", p.piston_speed},
          {"piston_thickness", p.piston_thickness},
          {"piston_density", p.piston_density},
          {"piston_mass", p.piston_mass},
          {"box_area", p.box_area},
          {"sphere_count", p.sphere_count},
          {"time_step", p.time_step},
          {"restitution", p.restitution},
          {"reference_speed", p.reference_speed},
          {"friction", p.friction},
          {"tangential_stiffness_ratio", p.tangential_stiffness_ratio},
          {"youngs_modulus", p.youngs_modulus},
          {"poisson_ratio", p.poisson_ratio},
          {"grain_density", p.grain_density},
          {"duration", p.duration},
          {"sample_interval", p.sample_interval},
          {"start_time", p.start_time},
          {"slice_thickness", p.slice_thickness},
          {"initial_height", p.initial_height}};
}

std::string granular_model(const LammpsContactLaw& law, double eta) {
  return "hertz " + num(law.kn) + " " + num(eta) + " tangential mindlin " + num(law.kt) + " 0.0 " +
         num(law.friction) + " damping " + (law.tsuji ? "tsuji" : "viscoelastic") +
         " limit_damping";
}

void write_data(const std::string& path, const System& system, const RadiusTypes& types,
                const ex::RunParameters& p, double z_top, const Provenance& provenance) {
  std::ofstream out(path);
  require(out.good(), "cannot write " + path);
  const Spheres& s = system.spheres;
  const double lx = system.box.lx, lz = system.box.lz;
  const std::size_t n = s.size();
  const int piston_type = static_cast<int>(types.count()) + 1;
  out << "LAMMPS data file: " << p.id << " (" << p.kind << ") from " << p.sample << ", "
      << provenance_banner(provenance) << "\n\n";
  out << n + 1 << " atoms\n" << piston_type << " atom types\n\n";
  out << "0 " << num(lx) << " xlo xhi\n0 " << num(lz) << " ylo yhi\n0 " << num(z_top)
      << " zlo zhi\n\n";
  out << "Atoms # sphere\n\n";
  for (std::size_t i = 0; i < n; ++i) {
    const double d = 2.0 * s.radius[i];
    const double density = s.mass[i] / (M_PI / 6.0 * d * d * d);
    const Vec3 x = position_to_lammps(s.position[i], lx, lz);
    out << i + 1 << " " << types.type_of(s.radius[i]) << " " << num(d) << " " << num(density) << " "
        << num(x.x()) << " " << num(x.y()) << " " << num(x.z()) << "\n";
  }
  // The piston body: a sphere of the piston's mass at the contact plane's
  // height, excluded from every interaction.
  const double d_piston = 2.0 * types.r_lo;
  const double rho_piston = p.piston_mass / (M_PI / 6.0 * std::pow(d_piston, 3));
  out << n + 1 << " " << piston_type << " " << num(d_piston) << " " << num(rho_piston) << " "
      << num(0.5 * lx) << " " << num(0.5 * lz) << " " << num(p.initial_height) << "\n";
  out << "\nVelocities\n\n";
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3 v = vector_to_lammps(s.velocity[i]);
    const Vec3 w = vector_to_lammps(s.spin[i]);
    out << i + 1 << " " << num(v.x()) << " " << num(v.y()) << " " << num(v.z()) << " " << num(w.x())
        << " " << num(w.y()) << " " << num(w.z()) << "\n";
  }
  out << n + 1 << " 0 0 " << num(-p.piston_speed) << " 0 0 0\n";
  require(out.good(), "failed writing " + path);
}

void write_input(const std::string& path, const ex::RunParameters& p, const ex::SliceGrid& grid,
                 const RadiusTypes& types, const LammpsContactLaw& law, std::size_t spheres,
                 std::int64_t steps, std::int64_t steps_per_sample, double applied_force,
                 int tile_x, int tile_z, const Provenance& provenance) {
  std::ofstream o(path);
  require(o.good(), "cannot write " + path);
  const std::size_t k = types.count();
  const int piston_type = static_cast<int>(k) + 1;
  const std::size_t piston_id = spheres + 1;
  const bool pulse = p.kind == "pulse";
  o << "# " << p.id << ": the project's " << p.kind << " experiment on LAMMPS\n"
    << "# written by " << provenance_banner(provenance) << "\n"
    << "# command: " << provenance.command_line << "\n"
    << "# sample: " << p.sample << " (t = " << num(p.start_time) << " s), tiled " << tile_x << " x "
    << tile_z << ": " << spheres << " spheres\n"
    << "# Reproduces dem/experiments/experiment.hpp; mapping in dem/lammps/ and docs/lammps.md.\n"
    << "#\n"
    << "# Axes: LAMMPS (X, Y, Z) = (x, -z, y) of the project (y vertical there), a proper\n"
    << "# rotation (spins transform as positions), Y wrapped into [0, lz).\n"
    << "#\n"
    << "# Contact law (project: dem/contact_model.hpp; LAMMPS: pair_style granular):\n"
    << "#   Y = " << num(p.youngs_modulus) << " Pa, nu = " << num(p.poisson_ratio)
    << ", rho = " << num(p.grain_density) << " kg/m^3\n"
    << "#   hertz k_n = 2 Y / (3 (1 - nu^2)) = " << num(law.kn)
    << " Pa: F = k_n sqrt(R_eff xi) xi = the project's k_n(r_eff) xi^(3/2) (exact)\n"
    << "#   mindlin k_t = kappa k_n = " << num(p.tangential_stiffness_ratio)
    << " x k_n = " << num(law.kt)
    << " Pa (times a = sqrt(R_eff xi): the project's kappa k_n sqrt(xi), exact;\n"
    << "#   linear_history would not multiply by a here, and be ~4000x stiffer)\n"
    << "#   x_gamma_t = 0 (no tangential dashpot), mu_s = mu = " << num(law.friction)
    << " (Coulomb on the clamped normal force, exact)\n";
  if (law.tsuji) {
    o << "#   damping tsuji: F_d = alpha_L sqrt(m_eff k_n a) xi_dot = the project's Tsuji\n"
      << "#   A xi^(1/4) xi_dot, A = alpha sqrt(m_eff k_n(r_eff)), alpha = " << brief(law.alpha)
      << " (e = " << num(law.restitution) << "), exact\n"
      << "#   for every pair with LAMMPS' coefficient c = "
      << (law.pairs.empty() ? 0.0 : law.pairs.front().eta)
      << " (its fit alpha_L(c) = alpha; c is not e).\n"
      << "#   Piston: m_eff = m M / (m + M) against LAMMPS' m, per class: within +-"
      << brief(100.0 * law.wall_max_error) << "%.\n";
  } else {
    o << "#   damping viscoelastic: F_d = eta_n0 m_eff sqrt(R_eff xi) xi_dot; the project's\n"
      << "#   F_d = A sqrt(xi) xi_dot, A = alpha v_ref^(-1/5) m_eff^(2/5) k_n(r_eff)^(3/5),\n"
      << "#   alpha = " << brief(law.alpha) << " (e = " << num(law.restitution)
      << " at v_ref = " << num(law.reference_speed)
      << " m/s), so eta_n0 = A / (m_eff sqrt(R_eff)) depends on\n"
      << "#   the pair (~ r^-2). Approximation: one eta_n0 per pair of " << k
      << " radius classes (atom types),\n"
      << "#   the geometric mean of the exact values at the classes' extremes: every contact's\n"
      << "#   damping within +-" << brief(100.0 * law.pair_max_error) << "% (pairs) and +-"
      << brief(100.0 * law.wall_max_error) << "% (walls, " << law.walls.size()
      << " fixes per wall) of the project's,\n#   e(v_ref) in [" << brief(law.restitution_low)
      << ", " << brief(law.restitution_high) << "].\n"
      << "#   One constant for all contacts (pair gran/hertz/history) would be off by up to\n"
      << "#   +-" << brief(100.0 * law.single_class_error) << "%, e(v_ref) in ["
      << brief(law.single_class_restitution_low) << ", " << brief(law.single_class_restitution_high)
      << "]. (This LAMMPS, 29 Sep 2021, has no damping coeff_restitution.)\n"
      << "#   Walls: R_eff = r, LAMMPS m_eff = m; bottom eta = A(m) / (m sqrt(r)), piston\n"
      << "#   eta = A(m M / (m + M)) / (m sqrt(r)) with M = " << brief(p.piston_mass)
      << " kg, per class as above.\n";
  }
  o << "#   limit_damping: F_n = max(0, F_e + F_d), as the project.\n"
    << "#   Not transferred: the sample's tangential springs (they start unloaded).\n"
    << "#   Differences left: LAMMPS' tangential contact velocity uses the full radii (the\n"
    << "#   project r - xi/2; relative difference ~ xi/2r < 1e-4).\n"
    << "# Radius classes (type: radius range [m], spheres):\n";
  for (std::size_t t = 0; t < k; ++t) {
    o << "#   " << t + 1 << ": " << brief(types.r_min[t]) << " - " << brief(types.r_max[t]) << ", "
      << types.members[t] << "\n";
  }
  o << "# Type " << piston_type << " is the piston body (atom " << piston_id
    << "), which interacts with nothing.\n\n";

  o << "units si\natom_style sphere\natom_modify map array\ndimension 3\nboundary p p f\n"
    << "# MPI ranks split the box horizontally only: the column is tall and its top empty\n"
    << "processors * * 1\n"
    << "comm_modify vel yes\n"
    << "read_data " << ExportFiles::kData << "\n\n";
  o << "group grains type 1:" << k << "\ngroup piston type " << piston_type << "\n";

  o << "\n# Pair interactions (eta_n0 per pair of classes; error bound in the comment)\n"
    << "pair_style granular\n"
    << "pair_coeff * " << piston_type << " " << granular_model(law, 0.0) << "\n";
  for (const PairCoefficient& c : law.pairs) {
    o << "pair_coeff " << c.type_i << " " << c.type_j << " " << granular_model(law, c.eta)
      << "  # +-" << brief(100.0 * c.max_error) << "%\n";
  }
  o << "neighbor 0.001 bin\nneigh_modify delay 0 every 1 check yes\n";
  for (int t = 1; t <= piston_type; ++t) {
    o << "neigh_modify exclude type " << t << " " << piston_type << "\n";
  }

  // Wall fix w acts on the radius classes first_type ... last_type.
  for (std::size_t w = 1; w <= law.walls.size(); ++w) {
    const WallCoefficient& c = law.walls[w - 1];
    o << "group wall_class" << w << " type " << c.first_type << ":" << c.last_type << "\n";
  }
  o << "\n# Bottom wall at Z = 0 (infinite mass)\n";
  for (std::size_t w = 1; w <= law.walls.size(); ++w) {
    const WallCoefficient& c = law.walls[w - 1];
    o << "fix bottom_" << w << " wall_class" << w << " wall/gran granular "
      << granular_model(law, c.eta_bottom) << " zplane 0.0 NULL contacts  # +-"
      << brief(100.0 * c.max_error_bottom) << "%\n";
  }
  const double z0 = p.initial_height;
  o << "\n# Piston: its contact plane follows the piston body (atom " << piston_id << ")\n"
    << "variable piston_z equal z[" << piston_id << "]\n"
    << "variable piston_dz equal v_piston_z-" << num(z0) << "\n"
    << "variable piston_vz equal vz[" << piston_id << "]\n"
    << "variable piston_ke equal 0.5*mass[" << piston_id << "]*vz[" << piston_id << "]^2\n"
    << "region piston_plane plane 0.0 0.0 " << num(z0)
    << " 0.0 0.0 -1.0 side in units box move NULL NULL v_piston_dz\n";
  for (std::size_t w = 1; w <= law.walls.size(); ++w) {
    const WallCoefficient& c = law.walls[w - 1];
    o << "fix piston_" << w << " wall_class" << w << " wall/gran/region granular "
      << granular_model(law, c.eta_piston) << " region piston_plane contacts  # +-"
      << brief(100.0 * c.max_error_piston) << "%\n";
  }
  // Wall force sums: contacts column 4 is the Z force on the grain.
  const std::size_t wall_fixes = law.walls.size();
  std::string bottom_sum, piston_sum;
  for (std::size_t t = 1; t <= wall_fixes; ++t) {
    o << "compute bottom_on_" << t << " grains reduce sum f_bottom_" << t << "[4]\n"
      << "compute piston_on_" << t << " grains reduce sum f_piston_" << t << "[4]\n";
    if (t > 1) {
      bottom_sum += '+';
      piston_sum += '+';
    }
    bottom_sum.append("c_bottom_on_").append(std::to_string(t));
    piston_sum.append("c_piston_on_").append(std::to_string(t));
  }
  o << "# force of the grains on the bottom wall (down, < 0) and on the piston (up, > 0)\n"
    << "variable bottom_force equal -(" << bottom_sum << ")\n"
    << "variable piston_contact_force equal -(" << piston_sum << ")\n";

  o << "\n# Velocity Verlet (as the engine) for grains and piston body\n"
    << "fix integrate_grains grains nve/sphere\nfix integrate_piston piston nve/sphere\n";
  if (pulse) {
    o << "# Pulse: kicked to " << num(-p.piston_speed)
      << " m/s (data file), then free: M Z'' = F_applied + contact forces\n"
      << "variable piston_force equal " << num(applied_force) << "+v_piston_contact_force\n"
      << "fix drive_piston piston setforce 0.0 0.0 v_piston_force\n";
  } else {
    o << "# Compression: constant " << num(-p.piston_speed)
      << " m/s (data file), no force on the body\n"
      << "fix drive_piston piston setforce 0.0 0.0 0.0\n";
  }

  const double top = grid.thickness * static_cast<double>(grid.count);
  o << "\n# Slices of " << num(grid.thickness) << " m from the bottom (" << grid.count
    << "), a sphere in the slice of its centre\n"
    << "compute slice grains chunk/atom bin/1d z 0.0 " << num(grid.thickness)
    << " units box bound z 0.0 " << num(top) << "\n"
    << "compute ke grains ke/atom\ncompute erot grains erotate/sphere/atom\n"
    << "# pair virial per atom (stress x volume, compression negative; kinetic part off)\n"
    << "compute virial grains stress/atom NULL virial\n"
    << "variable mass atom mass\nvariable mass_vz atom mass*vz\n";
  // Wall contacts' f (x) l per atom, l from the contact point (column 7 its
  // Z) to the centre: W_Za = (Z - Z_c) F_a (compression positive).
  const char* axis[3] = {"x", "y", "z"};
  for (int a = 0; a < 3; ++a) {
    std::string sum;
    for (std::size_t t = 1; t <= law.walls.size(); ++t) {
      for (const char* fix : {"bottom_", "piston_"}) {
        if (!sum.empty()) sum += "+";
        const std::string f = std::string("f_") + fix + std::to_string(t);
        sum += "(z-" + f + "[7])*" + f + "[" + std::to_string(2 + a) + "]";
      }
    }
    o << "variable wall_z" << axis[a] << " atom " << sum << "\n";
  }
  o << "fix slices grains ave/chunk 1 1 " << steps_per_sample
    << " slice v_mass v_mass_vz c_ke c_erot c_virial[1] c_virial[2] c_virial[3] c_virial[4] "
       "c_virial[5] c_virial[6] v_wall_zx v_wall_zy v_wall_zz norm none ave one file "
    << ExportFiles::kSlices << " format \" %.15g\"\n"
    << "fix globals all ave/time 1 1 " << steps_per_sample
    << " v_piston_z v_piston_vz v_piston_ke v_bottom_force v_piston_contact_force file "
    << ExportFiles::kGlobals << " format \" %.15g\"\n";

  const std::int64_t thermo_every = std::max<std::int64_t>(steps_per_sample, steps / 20);
  o << "\ntimestep " << num(p.time_step) << "\n"
    << "thermo_style custom step time cpu v_piston_z v_piston_contact_force\n"
    << "thermo " << thermo_every << "\nthermo_modify lost error norm no\n"
    << "run " << steps << "\n";
  require(o.good(), "failed writing " + path);
}

}  // namespace

ExportResult export_lammps(const std::string& sample, const ExportSpec& spec,
                           const std::string& directory, const Provenance& provenance) {
  validate(spec);
  const ex::ExperimentSpec& e = spec.experiment;
  Simulation loaded = load_checkpoint(sample, 1);
  require(loaded.piston().mode != PistonMode::kAbsent, sample + ": the sample has no piston");
  const System system = tiled(loaded.system(), spec.tile_x, spec.tile_z);
  const SimulationParams& params = loaded.params();
  check_time_step(system, params, e.time_step, e.piston_speed);

  if (!spec.engine_sample.empty()) {
    // The same state for the project's engine: a new Simulation starts with
    // unloaded tangential springs, as LAMMPS does.
    const std::filesystem::path parent = std::filesystem::path(spec.engine_sample).parent_path();
    if (!parent.empty()) std::filesystem::create_directories(parent);
    save_checkpoint(Simulation(system, params), spec.engine_sample);
  }

  ExportResult result;
  result.directory = directory;
  ex::RunParameters& p = result.parameters;
  p = ex::run_parameters(e, sample, system, params);
  if (e.id.empty()) p.id = std::filesystem::path(directory).filename().string();
  const Box& box = system.box;
  const Piston& piston = system.piston;
  result.grid = ex::SliceGrid::covering(piston.y, e.slice_thickness, box.area());
  result.spheres = system.spheres.size();
  result.steps_per_sample =
      std::max<std::int64_t>(1, std::llround(e.sample_interval / e.time_step));
  result.steps = result.steps_per_sample * std::llround(e.duration / e.sample_interval);

  ContactParams contact = params.contact;
  contact.restitution = e.restitution;
  const ContactModel model(params.material, contact);
  result.types = make_radius_types(system.spheres.radius, system.spheres.mass, spec.radius_types);
  result.law = map_contact_law(model, result.types, p.piston_mass, spec.wall_classes);

  // Room above the piston for a pulse's rebound; LAMMPS' box is fixed in Z.
  const double z_top = piston.y + std::max(0.25, 0.5 * piston.y);
  std::filesystem::create_directories(directory);
  const std::filesystem::path dir(directory);
  write_data((dir / ExportFiles::kData).string(), system, result.types, p, z_top, provenance);
  write_input((dir / ExportFiles::kInput).string(), p, result.grid, result.types, result.law,
              result.spheres, result.steps, result.steps_per_sample, piston.applied_force,
              spec.tile_x, spec.tile_z, provenance);

  nlohmann::json meta;
  meta["format"] = "impact dem export-lammps 1";
  meta["parameters"] = parameters_json(p);
  meta["grid"] = {{"thickness", result.grid.thickness},
                  {"count", result.grid.count},
                  {"area", result.grid.area}};
  meta["spheres"] = result.spheres;
  meta["piston_atom"] = result.spheres + 1;
  meta["steps"] = result.steps;
  meta["steps_per_sample"] = result.steps_per_sample;
  meta["tile"] = {spec.tile_x, spec.tile_z};
  meta["radius_types"] = result.types.count();
  meta["wall_fixes_per_wall"] = result.law.walls.size();
  meta["damping_error_bound"] = result.law.max_error;
  meta["engine_sample"] = spec.engine_sample;
  meta["provenance"] = {{"tool_version", provenance.tool_version},
                        {"git_commit", provenance.git_commit},
                        {"command_line", provenance.command_line}};
  std::ofstream out(dir / ExportFiles::kMetadata);
  out << meta.dump(2) << "\n";
  require(out.good(), "failed writing " + (dir / ExportFiles::kMetadata).string());
  return result;
}

}  // namespace impact::dem::lammps
