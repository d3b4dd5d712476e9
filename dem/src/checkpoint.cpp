#include "impact/dem/checkpoint.hpp"

#include <H5Cpp.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <type_traits>
#include <vector>

#include "impact/support/error.hpp"

namespace impact::dem {
namespace {

constexpr const char* kFormat = "impact-dem-checkpoint-1";

// --- writing ---------------------------------------------------------------

template <class T>
const H5::PredType& h5_type();
template <>
const H5::PredType& h5_type<double>() {
  return H5::PredType::NATIVE_DOUBLE;
}
template <>
const H5::PredType& h5_type<std::int32_t>() {
  return H5::PredType::NATIVE_INT32;
}
template <>
const H5::PredType& h5_type<std::int64_t>() {
  return H5::PredType::NATIVE_INT64;
}

template <class T>
void write_array(H5::Group& group, const std::string& name, const T* data, hsize_t rows,
                 hsize_t cols) {
  const hsize_t dims[2] = {rows, cols};
  H5::DataSpace space(2, dims);
  H5::DSetCreatPropList props;
  if (rows > 0) {
    const hsize_t chunk[2] = {std::min<hsize_t>(rows, 4096), cols};
    props.setChunk(2, chunk);
    props.setShuffle();
    props.setDeflate(6);
  }
  H5::DataSet set = group.createDataSet(name, h5_type<T>(), space, props);
  if (rows > 0) set.write(data, h5_type<T>());
}

void write_vec3s(H5::Group& group, const std::string& name, const std::vector<Vec3>& v) {
  write_array(group, name, v.empty() ? nullptr : v[0].data(), v.size(), 3);
}

template <class T>
void write_vector(H5::Group& group, const std::string& name, const std::vector<T>& v,
                  hsize_t cols = 1) {
  write_array(group, name, v.data(), v.size() / cols, cols);
}

template <class T>
void write_scalar(H5::Group& group, const std::string& name, T value) {
  const hsize_t dims[1] = {1};
  H5::DataSpace space(1, dims);
  H5::DataSet set = group.createDataSet(name, h5_type<T>(), space);
  set.write(&value, h5_type<T>());
}

// --- reading ---------------------------------------------------------------

template <class T>
std::vector<T> read_array(const H5::Group& group, const std::string& name, hsize_t cols) {
  if (!group.nameExists(name)) throw InputError("checkpoint lacks dataset '" + name + "'");
  H5::DataSet set = group.openDataSet(name);
  H5::DataSpace space = set.getSpace();
  hsize_t dims[2] = {0, 0};
  const int rank = space.getSimpleExtentNdims();
  if (rank < 1 || rank > 2) throw InputError("checkpoint dataset '" + name + "' has bad rank");
  space.getSimpleExtentDims(dims);
  const hsize_t have_cols = rank == 2 ? dims[1] : 1;
  if (have_cols != cols) {
    throw InputError("checkpoint dataset '" + name + "' has " + std::to_string(have_cols) +
                     " columns, expected " + std::to_string(cols));
  }
  std::vector<T> out(dims[0] * cols);
  if (!out.empty()) set.read(out.data(), h5_type<T>());
  return out;
}

std::vector<Vec3> read_vec3s(const H5::Group& group, const std::string& name,
                             std::size_t expected_rows) {
  const std::vector<double> flat = read_array<double>(group, name, 3);
  if (flat.size() != 3 * expected_rows) {
    throw InputError("checkpoint dataset '" + name + "' has " + std::to_string(flat.size() / 3) +
                     " rows, expected " + std::to_string(expected_rows));
  }
  std::vector<Vec3> out(expected_rows);
  for (std::size_t k = 0; k < expected_rows; ++k) {
    out[k] = Vec3(flat[3 * k], flat[3 * k + 1], flat[3 * k + 2]);
  }
  return out;
}

template <class T>
T read_scalar(const H5::Group& group, const std::string& name) {
  const std::vector<T> v = read_array<T>(group, name, 1);
  if (v.size() != 1) throw InputError("checkpoint scalar '" + name + "' is not a scalar");
  return v[0];
}

// The double-valued scalars of the parameters and the piston, by group and
// name; one table serves writing and reading.
template <class Params, class Sys>
auto scalar_fields(Params& p, Sys& sys) {
  using Ptr = std::conditional_t<std::is_const_v<Params>, const double*, double*>;
  struct Field {
    const char* group;
    const char* name;
    Ptr value;
  };
  return std::array<Field, 21>{{
      {"/params", "youngs_modulus", &p.material.youngs_modulus},
      {"/params", "poisson_ratio", &p.material.poisson_ratio},
      {"/params", "density", &p.material.density},
      {"/params", "restitution", &p.contact.restitution},
      {"/params", "reference_speed", &p.contact.reference_speed},
      {"/params", "friction", &p.contact.friction},
      {"/params", "tangential_stiffness_ratio", &p.contact.tangential_stiffness_ratio},
      {"/params", "time_step", &p.time_step},
      {"/params", "drag", &p.drag},
      {"/params", "skin", &p.skin},
      {"/params", "max_initial_overlap", &p.max_initial_overlap},
      {"/params", "collision_speed", &p.collision_speed},
      {"/params", "min_steps_per_collision", &p.min_steps_per_collision},
      {"/box", "lx", &sys.box.lx},
      {"/box", "lz", &sys.box.lz},
      {"/box", "time", &sys.time},
      {"/piston", "y", &sys.piston.y},
      {"/piston", "velocity", &sys.piston.velocity},
      {"/piston", "thickness", &sys.piston.thickness},
      {"/piston", "density", &sys.piston.density},
      {"/piston", "applied_force", &sys.piston.applied_force},
  }};
}

// The per-sphere 3-vectors of Spheres.
template <class S>
auto sphere_vec3_fields(S& s) {
  using Ptr = std::conditional_t<std::is_const_v<S>, const std::vector<Vec3>*, std::vector<Vec3>*>;
  return std::array<std::pair<const char*, Ptr>, 5>{{{"position", &s.position},
                                                     {"velocity", &s.velocity},
                                                     {"spin", &s.spin},
                                                     {"force", &s.force},
                                                     {"torque", &s.torque}}};
}

}  // namespace

void save_checkpoint(const Simulation& sim, const std::string& path) {
  try {
    H5::Exception::dontPrint();
    H5::H5File file(path, H5F_ACC_TRUNC);
    H5::Group root = file.openGroup("/");
    {
      H5::StrType str(H5::PredType::C_S1, H5T_VARIABLE);
      H5::Attribute attr = root.createAttribute("format", str, H5::DataSpace(H5S_SCALAR));
      attr.write(str, std::string(kFormat));
    }
    const SimulationParams& p = sim.params_;
    const System& sys = sim.system_;
    H5::Group params = file.createGroup("/params");
    H5::Group box = file.createGroup("/box");
    H5::Group piston = file.createGroup("/piston");
    for (const auto& field : scalar_fields(p, sys)) {
      H5::Group group = file.openGroup(field.group);
      write_scalar(group, field.name, *field.value);
    }
    write_scalar(params, "damping_model", static_cast<std::int32_t>(p.contact.damping));
    write_vector(params, "gravity", std::vector<double>(p.gravity.data(), p.gravity.data() + 3), 3);
    write_scalar(box, "step", sys.step);
    write_scalar(piston, "mode", static_cast<std::int32_t>(sys.piston.mode));
    write_scalar(piston, "force", sys.piston.force);
    write_scalar(piston, "reference_y", sim.piston_reference_y_);

    const Spheres& s = sys.spheres;
    H5::Group spheres = file.createGroup("/spheres");
    write_vector(spheres, "radius", s.radius);
    write_vector(spheres, "mass", s.mass);
    write_vector(spheres, "inertia", s.inertia);
    for (const auto& [name, values] : sphere_vec3_fields(s)) write_vec3s(spheres, name, *values);

    H5::Group neighbors = file.createGroup("/neighbors");
    write_vec3s(neighbors, "reference", sim.reference_);
    write_scalar(neighbors, "stale_forces", static_cast<std::int32_t>(sim.forces_stale_));

    // Contacts only (the pairs touching at the last force evaluation, and
    // any with a result or a spring, which are touching too): the others
    // have no history. A contact whose overlap rounded to zero has no
    // result but may have a spring.
    const PairArrays& pairs = sim.list_.pairs();
    std::vector<std::int32_t> ci, cj;
    std::vector<double> spring, force, cross, half;
    for (std::size_t k = 0; k < pairs.size(); ++k) {
      const PairResult& res = pairs.result[k];
      const bool open = pairs.touching[k] != 0 || res.half_overlap != 0.0 ||
                        pairs.spring[3 * k] != 0.0 || pairs.spring[3 * k + 1] != 0.0 ||
                        pairs.spring[3 * k + 2] != 0.0;
      if (!open) continue;
      ci.push_back(pairs.i[k]);
      cj.push_back(pairs.j[k]);
      for (int d = 0; d < 3; ++d) {
        spring.push_back(pairs.spring[3 * k + d]);
        force.push_back(res.force[d]);
        cross.push_back(res.cross[d]);
      }
      half.push_back(res.half_overlap);
    }
    H5::Group contacts = file.createGroup("/contacts");
    write_vector(contacts, "i", ci);
    write_vector(contacts, "j", cj);
    write_vector(contacts, "spring", spring, 3);
    write_vector(contacts, "force", force, 3);
    write_vector(contacts, "cross", cross, 3);
    write_vector(contacts, "half_overlap", half);

    H5::Group walls = file.createGroup("/walls");
    write_vec3s(walls, "bottom_spring", sim.bottom_spring_);
    write_vec3s(walls, "bottom_force", sim.bottom_force_);
    write_vector(walls, "bottom_overlap", sim.bottom_overlap_);
    write_vec3s(walls, "piston_spring", sim.piston_spring_);
    write_vec3s(walls, "piston_force", sim.piston_force_);
    write_vector(walls, "piston_overlap", sim.piston_overlap_);
  } catch (const H5::Exception& e) {
    throw InputError("cannot write checkpoint '" + path + "': " + e.getDetailMsg());
  }
}

Simulation load_checkpoint(const std::string& path, int threads) {
  try {
    H5::Exception::dontPrint();
    H5::H5File file(path, H5F_ACC_RDONLY);
    H5::Group root = file.openGroup("/");
    std::string format;
    if (root.attrExists("format")) {
      H5::Attribute attr = root.openAttribute("format");
      attr.read(attr.getStrType(), format);
    }
    if (format != kFormat) {
      throw InputError("'" + path + "' is not a DEM checkpoint (format '" + format +
                       "', expected '" + kFormat + "')");
    }
    SimulationParams p;
    System sys;
    for (const auto& field : scalar_fields(p, sys)) {
      *field.value = read_scalar<double>(file.openGroup(field.group), field.name);
    }
    const H5::Group params = file.openGroup("/params");
    const auto damping = read_scalar<std::int32_t>(params, "damping_model");
    if (damping != 0 && damping != 1) throw InputError("checkpoint has unknown damping model");
    p.contact.damping = static_cast<DampingModel>(damping);
    const std::vector<double> g = read_array<double>(params, "gravity", 3);
    if (g.size() != 3) throw InputError("checkpoint gravity is not a 3-vector");
    p.gravity = Vec3(g[0], g[1], g[2]);
    p.threads = threads;
    sys.step = read_scalar<std::int64_t>(file.openGroup("/box"), "step");
    const H5::Group piston = file.openGroup("/piston");
    const auto mode = read_scalar<std::int32_t>(piston, "mode");
    if (mode < 0 || mode > 2) throw InputError("checkpoint has unknown piston mode");
    sys.piston.mode = static_cast<PistonMode>(mode);
    sys.piston.force = read_scalar<double>(piston, "force");

    const H5::Group spheres = file.openGroup("/spheres");
    Spheres& s = sys.spheres;
    s.radius = read_array<double>(spheres, "radius", 1);
    const std::size_t n = s.radius.size();
    s.mass = read_array<double>(spheres, "mass", 1);
    s.inertia = read_array<double>(spheres, "inertia", 1);
    if (s.mass.size() != n || s.inertia.size() != n) {
      throw InputError("checkpoint sphere arrays have inconsistent lengths");
    }
    for (const auto& [name, values] : sphere_vec3_fields(s)) *values = read_vec3s(spheres, name, n);

    Simulation sim(Simulation::Restored{}, std::move(sys), p);
    const H5::Group neighbors = file.openGroup("/neighbors");
    sim.reference_ = read_vec3s(neighbors, "reference", n);
    sim.piston_reference_y_ = read_scalar<double>(piston, "reference_y");
    sim.forces_stale_ = read_scalar<std::int32_t>(neighbors, "stale_forces") != 0;
    sim.build_lists();

    const H5::Group contacts = file.openGroup("/contacts");
    const auto ci = read_array<std::int32_t>(contacts, "i", 1);
    const auto cj = read_array<std::int32_t>(contacts, "j", 1);
    const auto spring = read_array<double>(contacts, "spring", 3);
    const auto force = read_array<double>(contacts, "force", 3);
    const auto cross = read_array<double>(contacts, "cross", 3);
    const auto half = read_array<double>(contacts, "half_overlap", 1);
    const std::size_t m = ci.size();
    if (cj.size() != m || spring.size() != 3 * m || force.size() != 3 * m ||
        cross.size() != 3 * m || half.size() != m) {
      throw InputError("checkpoint contact arrays have inconsistent lengths");
    }
    PairArrays& pairs = sim.list_.pairs();
    std::size_t q = 0;
    for (std::size_t k = 0; k < m; ++k) {
      const std::uint64_t key = PairArrays::key(ci[k], cj[k]);
      while (q < pairs.size() && PairArrays::key(pairs.i[q], pairs.j[q]) < key) ++q;
      if (q == pairs.size() || PairArrays::key(pairs.i[q], pairs.j[q]) != key) {
        throw InputError("checkpoint contact (" + std::to_string(ci[k]) + ", " +
                         std::to_string(cj[k]) + ") is not a neighbour pair: corrupt file");
      }
      for (int d = 0; d < 3; ++d) {
        pairs.spring[3 * q + d] = spring[3 * k + d];
        pairs.result[q].force[d] = force[3 * k + d];
        pairs.result[q].cross[d] = cross[3 * k + d];
      }
      pairs.result[q].half_overlap = half[k];
      // (every saved pair is a contact, even one whose overlap rounded to
      // zero: only a contact keeps a spring, and the step loop on several
      // threads relies on that)
      pairs.touching[q] = 1;
    }

    const H5::Group walls = file.openGroup("/walls");
    sim.bottom_spring_ = read_vec3s(walls, "bottom_spring", n);
    sim.bottom_force_ = read_vec3s(walls, "bottom_force", n);
    sim.bottom_overlap_ = read_array<double>(walls, "bottom_overlap", 1);
    sim.piston_spring_ = read_vec3s(walls, "piston_spring", n);
    sim.piston_force_ = read_vec3s(walls, "piston_force", n);
    sim.piston_overlap_ = read_array<double>(walls, "piston_overlap", 1);
    if (sim.bottom_overlap_.size() != n || sim.piston_overlap_.size() != n) {
      throw InputError("checkpoint wall arrays have inconsistent lengths");
    }
    sim.update_near();  // after the contacts: it keeps every touching pair
    return sim;
  } catch (const H5::Exception& e) {
    throw InputError("cannot read checkpoint '" + path + "': " + e.getDetailMsg());
  }
}

}  // namespace impact::dem
