// Time integration: velocity Verlet for positions and spins.
//
// Velocity Verlet (Swope, Andersen, Berens & Wilson 1982, J. Chem. Phys. 76,
// 637) is second order and symplectic for conservative forces:
//   v(t + dt/2) = v(t) + dt/2 F(t) / m             (half kick)
//   x(t + dt)   = x(t) + dt v(t + dt/2)            (drift)
//   F(t + dt)   = F(x(t + dt), v(t + dt/2))        (forces; see below)
//   v(t + dt)   = v(t + dt/2) + dt/2 F(t + dt) / m (half kick)
// and the same for the spin with torque / moment of inertia (spheres have an
// isotropic inertia tensor, so orientation is not needed). Velocity-
// dependent forces (dashpot, friction, drag) see the half-step velocity, as
// in LAMMPS's fix nve/sphere; this keeps one force evaluation per step. The
// tangential spring is advanced with the same half-step velocities.
#pragma once

#include <cstddef>

#include "impact/dem/system.hpp"

namespace impact::dem {

// v += dt/2 F / m and w += dt/2 T / I over n components (3 per sphere, so a
// run of spheres at once), with 1/m and 1/I given per component. Written as
// straight loops over the components so that the compiler vectorises them.
inline void half_kick(std::size_t n, double* __restrict velocity, double* __restrict spin,
                      const double* __restrict force, const double* __restrict torque,
                      const double* __restrict inv_mass, const double* __restrict inv_inertia,
                      double half_dt) {
  for (std::size_t k = 0; k < n; ++k) {
    velocity[k] += (half_dt * inv_mass[k]) * force[k];
    spin[k] += (half_dt * inv_inertia[k]) * torque[k];
  }
}

// x += dt v over n components.
inline void drift(std::size_t n, double* __restrict position, const double* __restrict velocity,
                  double dt) {
  for (std::size_t k = 0; k < n; ++k) position[k] += dt * velocity[k];
}

}  // namespace impact::dem
