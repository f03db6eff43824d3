// The contact law, as small stateless sub-models of the pair geometry (PHYSICS.md, Eqs. 1-5).
// Sign conventions: n is the unit vector from grain i to grain j, t = (-n_z, n_x) its left normal;
// forces returned are those on grain j along n or t (grain i receives the opposite).
#ifndef DEM_CONTACT_HPP
#define DEM_CONTACT_HPP

#include <algorithm>
#include <cmath>
#include <numbers>

namespace dem {

/// Damping ratio of a linear spring-dashpot with normal restitution e_n (0 < e_n <= 1):
/// zeta = -ln e_n / sqrt(pi^2 + ln^2 e_n).
inline double damping_ratio(double e_n) {
  const double l = std::log(e_n);
  return -l / std::sqrt(std::numbers::pi * std::numbers::pi + l * l);
}

/// Dashpot coefficient of a pair of reduced mass m_eff: gamma_n = 2 zeta sqrt(m_eff k_n), so that a
/// binary collision has the restitution e_n whatever k_n and the grain sizes.
inline double pair_damping(double zeta, double m_eff, double k_n) { return 2.0 * zeta * std::sqrt(m_eff * k_n); }

/// Eq. 1: repulsive normal force k_n h - gamma_n v_n for overlap h > 0 and normal relative velocity
/// v_n (> 0 when separating), clipped at zero: the dashpot never pulls (PHYSICS.md). Positive pushes
/// the grains apart.
inline double normal_force(double k_n, double gamma_n, double overlap, double v_n) {
  return std::max(0.0, k_n * overlap - gamma_n * v_n);
}

/// Eq. 2: regularised Coulomb friction -min(gamma_t |v_t|, mu |F_n|) sign(v_t), on grain j, for the
/// tangential velocity v_t of j relative to i at the contact point (rotation included).
inline double tangential_force(double gamma_t, double mu, double f_n, double v_t) {
  const double cap = mu * f_n;
  return -std::clamp(gamma_t * v_t, -cap, cap);
}

/// Eqs. 3-5: attractive capillary force (positive pulls the grains together) of a bridge of volume
/// v_l between grains of effective diameter d_star = 2 d_i d_j / (d_i + d_j), at surface separation
/// `gap` (< 0 when overlapping). f_max = pi d_star Gamma (perfect wetting). Zero beyond rupture.
inline double capillary_force(double f_max, double v_l, double d_star, double rupture, double gap) {
  if (gap <= 0.0) return f_max;
  if (gap > rupture) return 0.0;
  return f_max * (1.0 - 1.0 / std::sqrt(1.0 + v_l / (std::numbers::pi * d_star * gap * gap)));
}

}  // namespace dem

#endif
