#include "pair_geometry.hpp"

#include "vector_clones.hpp"

#include <cmath>

namespace dem {

DEM_VECTOR_CLONES
void compute_pair_geometry(const PairGeometryPass& pass) {
  const double* __restrict x = pass.x;
  const double* __restrict z = pass.z;
  const std::int32_t* __restrict pair_i = pass.i;
  const std::int32_t* __restrict pair_j = pass.j;
  const double* __restrict sum_r = pass.sum_r;
  const std::uint8_t* __restrict bonded = pass.bonded;
  double* __restrict out_nx = pass.nx;
  double* __restrict out_nz = pass.nz;
  double* __restrict out_overlap = pass.overlap;
  std::uint8_t* __restrict out_in_reach = pass.in_reach;
  const double rupture = pass.rupture;
  const std::size_t count = pass.count;
  // Each entry reads grains and writes only its own outputs: no dependence between iterations (GCC
  // cannot prove it through the struct's pointers, __restrict notwithstanding).
#pragma GCC ivdep
  for (std::size_t k = 0; k < count; ++k) {
    const std::int32_t i = pair_i[k], j = pair_j[k];
    const double dx = x[j] - x[i], dz = z[j] - z[i];
    const double r2 = dx * dx + dz * dz;
    const double reach = bonded[k] != 0 ? sum_r[k] + rupture : sum_r[k];
    const bool in_reach = r2 < reach * reach;
    // Out of reach, r may be anything but is never 0 (reach > 0): the division stays finite.
    const double r = std::sqrt(r2);
    const double inv_r = 1.0 / r;
    out_nx[k] = dx * inv_r;
    out_nz[k] = dz * inv_r;
    out_overlap[k] = sum_r[k] - r;
    out_in_reach[k] = in_reach ? 1 : 0;
  }
}

}  // namespace dem
