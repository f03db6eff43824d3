// Elementary functions written to vectorise (no calls, no branches) where libm's would be a call per
// element: the sine of an impact angle, the sine and cosine of a sampled direction, e^x of the ejection
// speeds, and the standard normal's density and cdf at a truncation end. Each is tested against libm
// (tests/runtime/test_kernels.cpp); docs/performance.md says what each saved.
#ifndef SPLASH_INTERNAL_ELEMENTARY_HPP
#define SPLASH_INTERNAL_ELEMENTARY_HPP

#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>

namespace splash::detail {

struct SinCos {
  double sin, cos;
};

constexpr double inv_sqrt_2pi = 0.39894228040143267794;  ///< the standard normal's density at 0

/// The standard normal's density phi(z) and cdf Phi(z) at one point (the cdf through erfc, which keeps
/// its digits for z < 0): the terms a truncation end contributes to a truncated normal's moments.
struct NormalEnd {
  double density, cdf;
};
inline NormalEnd normal_end(double z) {
  constexpr double inv_sqrt2 = 0.70710678118654752440;
  return {inv_sqrt_2pi * std::exp(-0.5 * z * z), 0.5 * std::erfc(-z * inv_sqrt2)};
}

/// sin and cos of x in [-pi/4, pi/4] by their Taylor series, truncated where the next term is below
/// 1e-17. Written without calls or branches so that batched loops vectorise: libm's sin is a call per
/// element and was the cost of a whole evaluation (docs/performance.md).
inline SinCos sincos_reduced(double x) {
  const double x2 = x * x;
  const double sine = x + x * x2 * (-1.0 / 6 + x2 * (1.0 / 120 + x2 * (-1.0 / 5040 + x2 * (1.0 / 362880 +
                      x2 * (-1.0 / 39916800 + x2 * (1.0 / 6227020800 + x2 * (-1.0 / 1307674368000)))))));
  const double cosine = 1.0 + x2 * (-1.0 / 2 + x2 * (1.0 / 24 + x2 * (-1.0 / 720 + x2 * (1.0 / 40320 +
                        x2 * (-1.0 / 3628800 + x2 * (1.0 / 479001600 + x2 * (-1.0 / 87178291200 +
                        x2 * (1.0 / 20922789888000))))))));
  return {sine, cosine};
}

// pi/2 and pi rounded to double, and their remainders: a reduction a - pi/2_hi or pi_hi - a is exact
// where it is used (Sterbenz), and adding the remainder keeps the reduced angle to its last bit.
constexpr double pi_2_hi = std::numbers::pi / 2.0, pi_2_lo = 6.123233995736766e-17;
constexpr double pi_hi = std::numbers::pi, pi_lo = 1.2246467991473532e-16;

/// sin(theta) for an impact angle theta in [0, pi/2], within 1 ulp of the correctly rounded value
/// (tests/runtime/test_kernels.cpp checks it against libm): pi/2 - theta above pi/4.
inline double sin_impact_angle(double theta) {
  constexpr double pi_4 = 0.78539816339744830962;
  const bool upper = theta > pi_4;
  const SinCos r = sincos_reduced(upper ? (pi_2_hi - theta) + pi_2_lo : theta);
  return upper ? r.cos : r.sin;
}

/// sin and cos at the 257 angles k pi / 256 of [0, pi], each from libm at the exact angle (k times a
/// 40-bit part of pi / 256, exact, plus the rest by the first-order term): the nodes of
/// sincos_half_turn.
struct DirectionTable {
  static constexpr int steps = 256;
  static constexpr double step_hi = 0.012271846303079315;  // pi / 256 to 40 bits: k step_hi is exact
  static constexpr double step_lo = (pi_hi / steps - step_hi) + pi_lo / steps;
  double sin[steps + 1], cos[steps + 1];
  DirectionTable() {
    for (int k = 0; k <= steps; ++k) {
      const double hi = k * step_hi, lo = k * step_lo;
      sin[k] = std::sin(hi) + std::cos(hi) * lo;
      cos[k] = std::cos(hi) - std::sin(hi) * lo;
    }
  }
};

inline const DirectionTable& direction_table() {
  static const DirectionTable table;
  return table;
}

/// sin and cos of a direction above the bed, an angle in [0, pi] from the horizontal (a sampled rebound
/// or ejectum): the nearest node k pi / 256 from the table, and the angle-addition formulas with the
/// remainder d (|d| <= pi / 512, where sin d and cos d - 1 need three terms each). No branches (the
/// reduction to [-pi/4, pi/4] had three, on a random angle) and a third of sincos_reduced's operations:
/// a splash event takes six of these.
/// The node is rounded by adding 1.5 2^52 (its bits then hold k), not by a conversion to an integer:
/// AVX2 and AVX-512F have none from double to 64 bits, and 32-bit indices beside doubles do not
/// vectorise (ejecta_draws.cpp).
inline SinCos sincos_half_turn(const DirectionTable& t, double angle) {
  constexpr double shifter = 0x1.8p52;
  const double shifted = angle * (DirectionTable::steps / pi_hi) + shifter;
  const double kd = shifted - shifter;
  const std::int64_t k = std::bit_cast<std::int64_t>(shifted) - std::bit_cast<std::int64_t>(shifter);
  const double d = (angle - kd * DirectionTable::step_hi) - kd * DirectionTable::step_lo;
  const double d2 = d * d;
  const double sin_d = d + d * d2 * (-1.0 / 6 + d2 * (1.0 / 120 - d2 * (1.0 / 5040)));
  const double cos_d_minus_1 = d2 * (-0.5 + d2 * (1.0 / 24 - d2 * (1.0 / 720)));
  const double s = t.sin[k], c = t.cos[k];
  return {s + (s * cos_d_minus_1 + c * sin_d), c + (c * cos_d_minus_1 - s * sin_d)};
}

inline SinCos sincos_half_turn(double angle) { return sincos_half_turn(direction_table(), angle); }

/// 2^(j / 64), j = 0..63, from libm's exp2 (correctly rounded at these points on glibc): the nodes of
/// exp_branch_free.
struct ExpTable {
  static constexpr int steps = 64;
  double two_to[steps];
  ExpTable() {
    for (int j = 0; j < steps; ++j) two_to[j] = std::exp2(j / static_cast<double>(steps));
  }
};

inline const ExpTable& exp_table() {
  static const ExpTable table;
  return table;
}

/// e^x for |x| <= 700, within 2 ulp of libm's (tests/runtime/test_kernels.cpp): x = (64 m + j) ln 2 / 64
/// + r with |r| <= ln 2 / 128 (Cody and Waite's two-part ln 2 / 64, so k ln2_64_hi is exact), e^x =
/// 2^m 2^(j/64) e^r, e^r - 1 by its Taylor series to r^5 (the next term is below 4e-17 of it), in
/// Estrin's order (a chain of three steps, not five: vectorised, the loop waits on the chain). No
/// calls or branches, so that a loop over ejecta vectorises (libm's exp is a call per element).
inline double exp_branch_free(const ExpTable& t, double x) {
  constexpr double shifter = 0x1.8p52;  // shifted - shifter rounds x 64 / ln 2, and shifted's bits hold it
  constexpr double inv_ln2_64 = 92.332482616893658, ln2_64_hi = 0x1.62e42ff000000p-7,
                   ln2_64_lo = -0x1.718432a1b0e26p-41;
  const double shifted = x * inv_ln2_64 + shifter;
  const double kd = shifted - shifter;
  const std::int64_t k = std::bit_cast<std::int64_t>(shifted) - std::bit_cast<std::int64_t>(shifter);
  const double r = (x - kd * ln2_64_hi) - kd * ln2_64_lo;
  const double r2 = r * r;
  const double series_minus_1 = r + r2 * ((1.0 / 2 + r * (1.0 / 6)) + r2 * (1.0 / 24 + r * (1.0 / 120)));
  const double node = t.two_to[k & 63];
  const std::uint64_t two_to_m = static_cast<std::uint64_t>((k >> 6) + 1023) << 52;  // k >> 6 floors
  // node + node (e^r - 1): the small term's rounding is a fraction of an ulp of the sum.
  return (node + node * series_minus_1) * std::bit_cast<double>(two_to_m);
}

}  // namespace splash::detail

#endif
