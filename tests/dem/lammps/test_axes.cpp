// The frame change between the project (y vertical) and LAMMPS (Z vertical)
// must be a proper rotation, so that spins (axial vectors) transform like
// positions and a tensor's invariants (trace, eigenvalues) survive, and it
// must be undone exactly by its inverse. Tolerances: 1e-15 relative, i.e.
// rounding of the wrap into the periodic box.
#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include "impact/dem/lammps/axes.hpp"

namespace impact::dem::lammps {
namespace {

TEST(Axes, IsAProperRotationWithVerticalZ) {
  const Tensor r = project_to_lammps_rotation();
  EXPECT_NEAR(r.determinant(), 1.0, 1e-15);
  EXPECT_TRUE((r * r.transpose()).isIdentity(1e-15));
  // The project's vertical y is LAMMPS' Z; its x stays x.
  EXPECT_TRUE(vector_to_lammps(Vec3::UnitY()).isApprox(Vec3::UnitZ()));
  EXPECT_TRUE(vector_to_lammps(Vec3::UnitX()).isApprox(Vec3::UnitX()));
  // Cross products (torque = r x f, an axial vector) commute with the map.
  const Vec3 a(0.3, -1.2, 0.7), b(-0.4, 0.5, 2.0);
  EXPECT_TRUE(
      vector_to_lammps(a.cross(b)).isApprox(vector_to_lammps(a).cross(vector_to_lammps(b))));
  EXPECT_TRUE(vector_from_lammps(vector_to_lammps(a)).isApprox(a));
}

TEST(Axes, PositionsWrapIntoTheBoxAndComeBack) {
  const double lx = 0.15, lz = 0.15;
  for (const Vec3& x : {Vec3(0.01, 0.5, 0.02), Vec3(0.149, 1.7, 0.0), Vec3(0.0, 0.01, 0.1499)}) {
    const Vec3 l = position_to_lammps(x, lx, lz);
    EXPECT_GE(l.y(), 0.0);
    EXPECT_LT(l.y(), lz);
    EXPECT_DOUBLE_EQ(l.z(), x.y());
    const Vec3 back = position_from_lammps(l, lx, lz);
    EXPECT_NEAR(back.x(), x.x(), 1e-15);
    EXPECT_NEAR(back.y(), x.y(), 1e-15);
    // z comes back modulo the period
    EXPECT_NEAR(std::remainder(back.z() - x.z(), lz), 0.0, 1e-15);
  }
}

TEST(Axes, TensorsKeepTheirInvariants) {
  Tensor project;
  project << 3.0, 0.2, -0.1, 0.4, 7.0, 0.3, -0.2, 0.5, 2.0;
  const Tensor r = project_to_lammps_rotation();
  const Tensor lammps = r * project * r.transpose();
  // LAMMPS' ZZ is the project's yy (P_yy).
  EXPECT_DOUBLE_EQ(lammps(2, 2), project(1, 1));
  EXPECT_TRUE(tensor_from_lammps(lammps).isApprox(project, 1e-15));
  EXPECT_NEAR(lammps.trace(), project.trace(), 1e-14);
}

}  // namespace
}  // namespace impact::dem::lammps
