// Moments of the COMSALT splash (ComsaltLaws, event.hpp) at one impact, as its sampler draws it: the
// ejecta under its summed-speed bound (comsalt_bound.hpp), Gauss-Legendre quadrature (rise_cut.hpp's
// integrate) for e = sqrt(X) and for the angles' clipped exponentials, whose clips put point masses at
// their ends.
#include "comsalt_bound.hpp"
#include "comsalt_draws.hpp"
#include "event_laws.hpp"
#include "family_kinds.hpp"
#include "impact_raw.hpp"
#include "rise_cut.hpp"

#include <cmath>

namespace splash::detail {
namespace {

// 20-node panels over the clipped ranges: e's normal and the angles' exponentials are smooth there, so
// that two panels reach the accuracy of the other families' moments (Comsalt.MomentsAreTheIntegrals...
// holds them to 1e-12 of tanh-sinh integrals).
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

// Its families do not depend on the impact angle or the bed's covariate.
ImpactRaw ComsaltKind::raw(const BedCovariates&, double fr, double, double n_mean) const {
  ImpactRaw r;
  const double p = comsalt_rebound_probability(laws, fr);
  r.probability = p;
  r.e = clipped_root_normal(laws.e_squared_mean, laws.e_squared_sd, laws.e_squared_lo, laws.e_squared_hi);
  // The angle is independent of e: E[e cos] = E[e] E[cos], E[e^2 cos^2] = E[e^2] E[cos^2].
  r.rebound_angle = clipped_exponential_angle(laws.rebound_angle_mean_deg * radians_per_degree,
                                              laws.angle_lo_deg * radians_per_degree, laws.angle_hi_deg * radians_per_degree);
  r.rebound_vx = {fr * r.e.m1 * r.rebound_angle.cos.m1, fr * fr * r.e.m2 * r.rebound_angle.cos.m2};
  r.rebound_vz = {fr * r.e.m1 * r.rebound_angle.sin.m1, fr * fr * r.e.m2 * r.rebound_angle.sin.m2};

  // The count N is floor(N) + 1 with the probability of its fractional part f, else floor(N), and the
  // ejecta launched of those under the bound. Each speed is exponential with mean s (1 - e), e = 0
  // without a rebound, and the speed left Fr (1 - e): in units of s (1 - e) the budget Fr / s, and the
  // ejecta (count and speeds over the mean) are independent of e. So E[sum v] = s E[1 - e] E[sum x],
  // E[sum v^2] = s^2 E[(1 - e)^2] E[sum x^2].
  // Under the no-rebound rule, below one mean ejectum only the rebounding share p of the impacts
  // ejects: the count's moments scale by p, and the ejecta's (1 - e) is the rebounds' alone.
  const double whole = std::floor(n_mean), f = n_mean - whole;
  const double s = laws.ejection_speed_scale;
  const auto [down, up] = bounded_ejecta(fr / s, static_cast<int>(whole), energy_redraws);
  auto mix = [f](double a, double b) { return (1.0 - f) * a + f * b; };
  const bool rebounds_only = laws.no_rebound_rule && n_mean < 1.0;
  const double ejecting = rebounds_only ? p : 1.0;  // the share of impacts that may eject
  const double count = ejecting * mix(down.count, up.count);
  r.count = {count, ejecting * mix(down.count_squared, up.count_squared)};
  r.count_mean = count;
  const double q = rebounds_only ? 1.0 : p;  // the rebounds' share of the ejecting impacts
  const double one_minus_e = q * (1.0 - r.e.m1) + (1.0 - q);
  const double one_minus_e2 = q * (1.0 - 2.0 * r.e.m1 + r.e.m2) + (1.0 - q);
  // Per ejectum: the sums over the ejecta's mean number (0 when none can launch).
  const double per = count > 0.0 ? 1.0 / count : 0.0;
  r.speed = {s * one_minus_e * ejecting * mix(down.speed_sum, up.speed_sum) * per,
             s * s * one_minus_e2 * ejecting * mix(down.speed_square_sum, up.speed_square_sum) * per};
  r.ejection_angle = clipped_exponential_angle(laws.ejection_angle_mean_deg * radians_per_degree,
                                               laws.angle_lo_deg * radians_per_degree, laws.angle_hi_deg * radians_per_degree);
  r.ejection_vx = {r.speed.m1 * r.ejection_angle.cos.m1, r.speed.m2 * r.ejection_angle.cos.m2};
  r.ejection_vz = {r.speed.m1 * r.ejection_angle.sin.m1, r.speed.m2 * r.ejection_angle.sin.m2};

  r.energy_out = p * fr * fr * r.e.m2 + count * r.speed.m2;
  r.momentum_out_x = p * r.rebound_vx.m1 + count * r.ejection_vx.m1;
  r.momentum_out_z = p * r.rebound_vz.m1 + count * r.ejection_vz.m1;
  return r;
}

}  // namespace splash::detail
