#include "integration.hpp"

#include "vector_clones.hpp"

#include <cmath>
#include <cstdint>

namespace dem {

DEM_VECTOR_CLONES
void half_kick(std::size_t n, double half_dt, const double* __restrict fx, const double* __restrict fz,
               const double* __restrict torque, const double* __restrict inv_mass, const double* __restrict inv_inertia,
               const double* __restrict gravity, double* __restrict vx, double* __restrict vz, double* __restrict w) {
  for (std::size_t i = 0; i < n; ++i) {
    vx[i] += half_dt * fx[i] * inv_mass[i];
    vz[i] += half_dt * (fz[i] * inv_mass[i] - gravity[i]);
    w[i] += half_dt * torque[i] * inv_inertia[i];
  }
}

DEM_VECTOR_CLONES
DriftCheck drift(std::size_t n, double dt, const double* __restrict trigger, const double* __restrict vx,
                 const double* __restrict vz, const double* __restrict w, const double* __restrict x_built,
                 const double* __restrict z_built, double* __restrict x, double* __restrict z) {
  // Flags as wide as a double, ORed, rather than a running maximum and sum: the loop vectorises.
  std::int64_t moved_far = 0, broken = 0;
  for (std::size_t i = 0; i < n; ++i) {
    x[i] += dt * vx[i];
    z[i] += dt * vz[i];
    const double ddx = x[i] - x_built[i], ddz = z[i] - z_built[i];
    moved_far |= ddx * ddx + ddz * ddz > trigger[i] ? 1 : 0;
    broken |= std::isfinite(x[i] + z[i] + w[i]) ? 0 : 1;  // NaN or infinity anywhere
  }
  return {moved_far != 0, broken != 0};
}

}  // namespace dem
