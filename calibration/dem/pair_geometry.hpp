// The first pass of the force computation: each neighbour pair's distance, unit normal and overlap,
// over the whole list in a loop without branches that the compiler vectorises (AVX-512 and AVX2
// clones, no FMA contraction: the same bits as scalar code). It takes the square root and the
// division, the long-latency part of a contact, out of the force loop, which then runs at the pace
// of its additions instead of waiting on them (docs/performance.md).
//
// A 3D engine keeps the shape of this pass with a third component of the normal.
#ifndef DEM_PAIR_GEOMETRY_HPP
#define DEM_PAIR_GEOMETRY_HPP

#include <cstddef>
#include <cstdint>

namespace dem {

/// What the pass reads and writes. Grain arrays (x, z: centres, d) are indexed by grain; pair arrays
/// by entry, `count` of them: the grains i < j, r_i + r_j, and whether the pair holds a bridge.
struct PairGeometryPass {
  const double* x;
  const double* z;

  std::size_t count;
  const std::int32_t* i;
  const std::int32_t* j;
  const double* sum_r;
  const std::uint8_t* bonded;
  double rupture;  ///< a bridge reaches this far beyond contact (Eq. 5), d

  // Outputs, per entry: the unit normal from i to j, the overlap r_i + r_j - |x_j - x_i| (< 0 apart),
  // d, and whether the pair is in reach (touching, or bridged within rupture); an entry out of reach
  // exerts nothing, and its other outputs are not to be used.
  double* nx;
  double* nz;
  double* overlap;
  std::uint8_t* in_reach;
};

/// Runs the pass. Raises no floating-point exception that scalar code on the entries in reach would
/// not (two grains at one centre divide by zero, as they would there).
void compute_pair_geometry(const PairGeometryPass& pass);

}  // namespace dem

#endif
