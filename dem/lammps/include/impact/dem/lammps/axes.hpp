// The one place where the project's axes meet LAMMPS' axes.
//
// The project's engine has y vertical (dem/system.hpp: the box is
// [0, lx) x [0, inf) x [0, lz), gravity along -y, the bottom wall at y = 0).
// LAMMPS' walls and slices are most naturally written with z vertical
// (`fix wall/gran ... zplane`, `compute chunk/atom bin/1d z`; see
// https://docs.lammps.org/fix_wall_gran.html and
// https://docs.lammps.org/compute_chunk_atom.html). The map between the two
// is the proper rotation by +90 degrees about x,
//
//   LAMMPS (X, Y, Z) = (x, -z, y),        R = [[1, 0, 0], [0, 0, -1], [0, 1, 0]],
//
// (det R = +1), so that positions, velocities, forces and angular velocities
// (axial vectors, which a proper rotation maps like polar ones) all
// transform with the same V = R v, and a tensor with S = R s R^T. A
// reflection such as swapping y and z would flip the sign of every spin.
// Positions are then wrapped into the periodic box [0, lx) x [0, lz) x
// [0, Z): Y = -z mod lz. Everything that crosses between the frames goes
// through these functions.
#pragma once

#include <Eigen/Core>
#include <cmath>

namespace impact::dem::lammps {

using Vec3 = Eigen::Vector3d;
using Tensor = Eigen::Matrix3d;

// R: project frame -> LAMMPS frame.
inline Tensor project_to_lammps_rotation() {
  Tensor r;
  r << 1.0, 0.0, 0.0, 0.0, 0.0, -1.0, 0.0, 1.0, 0.0;
  return r;
}

// x in [0, length): x - length floor(x / length), with the rounding case
// x / length -> 1 mapped to 0.
inline double wrap_periodic(double x, double length) {
  double w = x - length * std::floor(x / length);
  if (w >= length) w -= length;
  return w;
}

// A vector (velocity, force, angular velocity): V = R v.
inline Vec3 vector_to_lammps(const Vec3& v) {
  return Vec3(v.x(), -v.z(), v.y());
}
// v = R^T V.
inline Vec3 vector_from_lammps(const Vec3& v) {
  return Vec3(v.x(), v.z(), -v.y());
}

// A position in the project's box (lx, lz) to LAMMPS' box [0, lx) x [0, lz) x [0, Z).
inline Vec3 position_to_lammps(const Vec3& x, double lx, double lz) {
  const Vec3 r = vector_to_lammps(x);
  return Vec3(wrap_periodic(r.x(), lx), wrap_periodic(r.y(), lz), r.z());
}
inline Vec3 position_from_lammps(const Vec3& x, double lx, double lz) {
  const Vec3 r = vector_from_lammps(x);
  return Vec3(wrap_periodic(r.x(), lx), r.y(), wrap_periodic(r.z(), lz));
}

// A tensor: s = R^T S R.
inline Tensor tensor_from_lammps(const Tensor& s) {
  const Tensor r = project_to_lammps_rotation();
  return r.transpose() * s * r;
}

}  // namespace impact::dem::lammps
