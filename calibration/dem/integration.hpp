// The passes of velocity Verlet over grains held as structure of arrays: the half kick and the
// drift, each a loop the compiler vectorises (AVX-512 and AVX2 clones, no FMA contraction: the same
// bits as scalar code). Dimensionless units of world.hpp.
#ifndef DEM_INTEGRATION_HPP
#define DEM_INTEGRATION_HPP

#include <cstddef>

namespace dem {

/// Half kick of n grains: v += dt/2 (F/m - g), w += dt/2 T/I. gravity[i] is g for a grain and 0 for
/// a wall, whose inverse mass and inertia are 0 too.
void half_kick(std::size_t n, double half_dt, const double* fx, const double* fz, const double* torque,
               const double* inv_mass, const double* inv_inertia, const double* gravity, double* vx, double* vz,
               double* w);

/// What a drift found.
struct DriftCheck {
  bool moved_far;  ///< some grain is farther than sqrt(its trigger) from where the neighbour list was built
  bool broken;     ///< some grain's position or rotation is not finite
};

/// Drift of n grains: x += dt v. Reports against the positions at the last rebuild (x_built, z_built)
/// and each grain's squared displacement that calls for a new neighbour list (trigger).
DriftCheck drift(std::size_t n, double dt, const double* trigger, const double* vx, const double* vz,
                 const double* w, const double* x_built, const double* z_built, double* x, double* z);

}  // namespace dem

#endif
