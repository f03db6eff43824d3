#include "ejecta_draws.hpp"

#include "distributions/draws.hpp"
#include "elementary.hpp"

#include <bit>
#include <cstdint>

namespace splash::detail {
namespace {

constexpr int lanes = EjectaCandidates::lanes;
constexpr int normals = 2 * lanes;  // a speed's and an angle's for each candidate

// The block's draw, its vector passes inlined: cloned for AVX-512 and AVX2 (chosen at load time) over
// a baseline x86-64 build. FMA contraction is off for this file, so every clone gives the baseline's
// bits.
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__)
#define SPLASH_VECTOR_CLONES __attribute__((target_clones("avx512f", "avx2", "default")))
#else
#define SPLASH_VECTOR_CLONES
#endif

/// Bit l set where flags[l] (0 or 1) is: the lanes that leave the vector path, visited by their set
/// bits (a branch on each lane's flag is mispredicted as often as the flag is set). A sum of 64-bit
/// shifts: with an OR of 32-bit ones whole events were slower (x 1.04 dry, x 1.05 wet, eight paired
/// runs, docs/performance.md).
unsigned mask_of(const std::int64_t* flags, int n) {
  std::uint64_t mask = 0;
  for (int l = 0; l < n; ++l) mask += static_cast<std::uint64_t>(flags[l]) << l;
  return static_cast<unsigned>(mask);
}

/// The ziggurat's common path (draws.hpp's standard_normal) on each of `normals` draws: the signed
/// value, and the mask of those outside their layer's rectangle (where `value` holds the magnitude).
inline unsigned ziggurat_rectangles(const std::uint64_t* bits, double* value) {
  std::int64_t outside[normals];  // 64-bit lanes throughout: mixed widths do not vectorise
#pragma omp simd
  for (int l = 0; l < normals; ++l) {
    const std::uint64_t b = bits[l];
    const std::uint64_t layer = b & 0xFF;
    const double z = ziggurat_unit(b) * ziggurat.x[layer];
    outside[l] = z >= ziggurat.x[layer + 1];
    const std::uint64_t sign = outside[l] ? 0 : (b & 0x100) << 55;  // bit 8 to the sign bit
    value[l] = std::bit_cast<double>(std::bit_cast<std::uint64_t>(z) | sign);
  }
  return mask_of(outside, normals);
}

/// Each candidate's angle from its parent normal draw w, and the mask of those outside [0, pi] where
/// that matters (a drawn candidate whose speed can rise).
inline unsigned angles(const EjectaParent& p, int count, const double* z, const double* w, double* angle) {
  std::int64_t outside[lanes];
#pragma omp simd
  for (int l = 0; l < lanes; ++l) {
    angle[l] = p.angle + p.angle_per_z * z[l] + p.angle_sd_given_speed * w[l];
    outside[l] = (l < count) & (z[l] > p.z_cut) & (angle[l] < 0.0 || angle[l] > pi_hi);
  }
  return mask_of(outside, lanes);
}

/// Candidate l's velocity from its standardised ln speed z and its angle (rad), and whether it rises.
inline std::int64_t candidate(const EjectaParent& p, const DirectionTable& directions, const ExpTable& exponentials,
                              double z, double angle, EjectaCandidates& __restrict out, int l) {
  const double ln_speed = p.ln_speed + p.ln_speed_sd * z;
  // exp_branch_free's domain ends at 700; a speed's ln stays far below it.
  const double speed = exp_branch_free(exponentials, ln_speed < 700.0 ? ln_speed : 700.0);
  // A candidate whose speed cannot rise kept its angle unchecked: clamped, to stay on the table.
  const double a = angle < 0.0 ? 0.0 : (angle > pi_hi ? pi_hi : angle);
  const SinCos direction = sincos_half_turn(directions, a);
  const double vz = speed * direction.sin;
  out.speed_squared[l] = speed * speed;
  out.vx[l] = speed * direction.cos;
  out.vz[l] = vz;
  return (z > p.z_cut) & (vz >= p.min_vz);  // & (not &&): no branch in the loop
}

/// Velocities, and which of the `count` drawn candidates rise.
inline void velocities(const EjectaParent& p, int count, const double* __restrict z, const double* __restrict angle,
                       EjectaCandidates& __restrict out) {
  const DirectionTable& directions = direction_table();
  const ExpTable& exponentials = exp_table();
  std::int64_t rises[lanes];
#pragma omp simd
  for (int l = 0; l < lanes; ++l) rises[l] = candidate(p, directions, exponentials, z[l], angle[l], out, l);
  out.rising = mask_of(rises, lanes) & ((1u << count) - 1u);
}

}  // namespace

SPLASH_VECTOR_CLONES
void draw_ejecta_candidates(const EjectaParent& p, int count, Generator& g, EjectaCandidates& out) {
  // The speeds' draws, then the angles': lanes beyond `count` hold zeros (the normal 0, never rare).
  std::uint64_t bits[normals] = {};
  for (int l = 0; l < count; ++l) bits[l] = g.next();
  for (int l = 0; l < count; ++l) bits[lanes + l] = g.next();
  double normal[normals];
  // About one draw in a hundred: the wedges and the tail.
  for (unsigned m = ziggurat_rectangles(bits, normal); m != 0; m &= m - 1) {
    const int l = std::countr_zero(m);
    const double sign = (bits[l] & 0x100) ? -1.0 : 1.0;
    normal[l] = standard_normal_outside(g, static_cast<int>(bits[l] & 0xFF), sign, normal[l]);
  }
  const double* z = normal;          // the standardised ln speeds
  const double* w = normal + lanes;  // the angles' parent draws
  double angle[lanes];
  const unsigned outside = angles(p, count, z, w, angle);
  out.count = count;
  velocities(p, count, z, angle, out);
  // The angle given z is truncated to [0, pi]: redrawn inside, and its candidate computed again. After
  // the vector pass rather than before it, which would wait on these scalar stores.
  for (unsigned m = outside; m != 0; m &= m - 1) {
    const int l = std::countr_zero(m);
    const double a = truncated_normal(p.angle + p.angle_per_z * z[l], p.angle_sd_given_speed, 0.0, pi_hi, g);
    const auto rises = static_cast<unsigned>(candidate(p, direction_table(), exp_table(), z[l], a, out, l));
    out.rising = (out.rising & ~(1u << l)) | (rises << l);
  }
}

}  // namespace splash::detail
