// Moments of the COMSALT splash (ComsaltLaws, event.hpp) at one impact: closed forms for the count and
// the ejection speeds, Gauss-Legendre quadrature (rise_cut.hpp's integrate) for e = sqrt(X) and for the
// angles' clipped exponentials, whose clips put point masses at their ends.
#include "comsalt_draws.hpp"
#include "event_laws.hpp"
#include "impact_raw.hpp"
#include "rise_cut.hpp"

#include <cmath>

namespace splash::detail {
namespace {

// 20-node panels over the clipped ranges: e's normal and the angles' exponentials are smooth there, so
// that two panels reach the accuracy of the other families' moments (the test's Simpson reference
// agrees to 1e-10).
constexpr int panels = 2;

/// E[sqrt(X)], E[X] of X ~ normal(mu, sd) clipped to [lo, hi]: e's first two raw moments.
Raw clipped_root_normal(double mu, double sd, double lo, double hi) {
  const double below = normal_mass(-HUGE_VAL, (lo - mu) / sd), above = normal_mass((hi - mu) / sd, HUGE_VAL);
  Raw r{below * std::sqrt(lo) + above * std::sqrt(hi), below * lo + above * hi};
  const double a = std::fmax(lo, mu - 9.0 * sd), b = std::fmin(hi, mu + 9.0 * sd);
  if (a < b) {  // over e = sqrt(x), where the integrand is smooth (sqrt(x) is not at x = 0)
    integrate(std::sqrt(a), std::sqrt(b), panels, [&](double e, double w) {
      const double z = (e * e - mu) / sd;
      const double density = w * 2.0 * e * inv_sqrt_2pi / sd * std::exp(-0.5 * z * z);
      r.m1 += density * e;
      r.m2 += density * e * e;
    });
  }
  return r;
}

/// An exponential of the given mean clipped to [lo, hi] (radians): the angle, its cosine and its sine.
AngleRaw clipped_exponential_angle(double mean, double lo, double hi) {
  AngleRaw r;
  auto add = [&r](double a, double weight) {
    const double c = std::cos(a), s = std::sin(a);
    r.angle.add({a, a * a}, weight);
    r.cos.add({c, c * c}, weight);
    r.sin.add({s, s * s}, weight);
  };
  add(lo, -std::expm1(-lo / mean));
  add(hi, std::exp(-hi / mean));
  integrate(lo, hi, panels, [&](double a, double w) { add(a, w * std::exp(-a / mean) / mean); });
  return r;
}

}  // namespace

ImpactRaw comsalt_impact_raw(const ComsaltLaws& laws, double fr, double n_mean) {
  ImpactRaw r;
  const double p = comsalt_rebound_probability(laws, fr);
  r.probability = p;
  r.e = clipped_root_normal(laws.e_squared_mean, laws.e_squared_sd, laws.e_squared_lo, laws.e_squared_hi);
  // The angle is independent of e: E[e cos] = E[e] E[cos], E[e^2 cos^2] = E[e^2] E[cos^2].
  r.rebound_angle = clipped_exponential_angle(laws.rebound_angle_mean_deg * radians_per_degree,
                                              laws.angle_lo_deg * radians_per_degree, laws.angle_hi_deg * radians_per_degree);
  r.rebound_vx = {fr * r.e.m1 * r.rebound_angle.cos.m1, fr * fr * r.e.m2 * r.rebound_angle.cos.m2};
  r.rebound_vz = {fr * r.e.m1 * r.rebound_angle.sin.m1, fr * fr * r.e.m2 * r.rebound_angle.sin.m2};

  // The count is floor(N) + 1 with the probability of N's fractional part f, else floor(N).
  const double whole = std::floor(n_mean), f = n_mean - whole;
  r.count = {n_mean, whole * whole + f * (2.0 * whole + 1.0)};
  r.count_mean = n_mean;

  // Each ejectum's speed is exponential with mean s (1 - e), e = 0 without a rebound, whatever the
  // count: E[v] = s (1 - p E[e]), E[v^2] = 2 s^2 E[(1 - e)^2].
  const double s = laws.ejection_speed_scale;
  const double one_minus_e2 = p * (1.0 - 2.0 * r.e.m1 + r.e.m2) + (1.0 - p);
  r.speed = {s * (1.0 - p * r.e.m1), 2.0 * s * s * one_minus_e2};
  r.ejection_angle = clipped_exponential_angle(laws.ejection_angle_mean_deg * radians_per_degree,
                                               laws.angle_lo_deg * radians_per_degree, laws.angle_hi_deg * radians_per_degree);
  r.ejection_vx = {r.speed.m1 * r.ejection_angle.cos.m1, r.speed.m2 * r.ejection_angle.cos.m2};
  r.ejection_vz = {r.speed.m1 * r.ejection_angle.sin.m1, r.speed.m2 * r.ejection_angle.sin.m2};

  r.energy_out = p * fr * fr * r.e.m2 + n_mean * r.speed.m2;
  r.momentum_out_x = p * r.rebound_vx.m1 + n_mean * r.ejection_vx.m1;
  r.momentum_out_z = p * r.rebound_vz.m1 + n_mean * r.ejection_vz.m1;
  return r;
}

}  // namespace splash::detail
