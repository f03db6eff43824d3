// The rise cut of the ejecta's velocities (EventLaws::ejecta_rise): an ejectum counts only when its
// vertical speed can lift it `rise` grain diameters, v_z = v sin(angle) >= sqrt(2 rise) in units of
// sqrt(g d). A velocity of the splash event is a pair of a magnitude x(z), increasing in a standard
// normal z (an ejectum's speed exp(mu + sigma z); a rebound's e = mean + sd z, which has no cut), and
// an angle whose normal, given z, has centre mu_a + rho sd_a z and sd sd_a sqrt(1 - rho^2), truncated
// to (0, pi) (event.hpp). What the cut keeps of such a pair is an integral over z of the angle's mass
// in the window where it rises.
//
// Shared by the moments (moments.cpp) and the fit of the families to the DEM (calibration/fit/
// event_fit.cpp), so that the fitted likelihood and the moments integrate the same cut the same way.
#ifndef SPLASH_SRC_RISE_CUT_HPP
#define SPLASH_SRC_RISE_CUT_HPP

#include "elementary.hpp"

#include <boost/math/quadrature/gauss.hpp>

#include <cmath>

namespace splash::detail {

using GaussRule = boost::math::quadrature::gauss<double, 20>;

/// f(x, w) at Gauss-Legendre nodes x with weights w on [a, b] cut in `panels` equal panels.
template <typename F>
void integrate(double a, double b, int panels, F&& f) {
  const double h = (b - a) / panels;
  const auto& x = GaussRule::abscissa();
  const auto& w = GaussRule::weights();
  for (int k = 0; k < panels; ++k) {
    const double centre = a + (k + 0.5) * h, half = 0.5 * h;
    for (std::size_t i = 0; i < x.size(); ++i) {
      f(centre - half * x[i], half * w[i]);
      f(centre + half * x[i], half * w[i]);
    }
  }
}

/// Phi(b) - Phi(a) of the standard normal, from whichever tail keeps its digits.
inline double normal_mass(double a, double b) {
  constexpr double inv_sqrt2 = 0.70710678118654752440;
  return a > 0.0 ? 0.5 * (std::erfc(a * inv_sqrt2) - std::erfc(b * inv_sqrt2))
                 : 0.5 * (std::erfc(-b * inv_sqrt2) - std::erfc(-a * inv_sqrt2));
}

/// The angles [lo, hi] within [0, pi] at which speed v rises: v sin(angle) >= min_vz (empty: lo > hi).
struct RiseWindow {
  double lo, hi;
  bool empty() const { return !(lo < hi); }
};
inline RiseWindow rise_window(double speed, double min_vz) {
  if (min_vz <= 0.0) return {0.0, pi_hi};
  if (!(speed > min_vz)) return {1.0, 0.0};
  const double a = std::asin(min_vz / speed);
  return {a, pi_hi - a};
}

/// The share of an angle's normal(centre, sd) truncated to (0, pi) that lies in the window (1 for the
/// whole of it, however far the normal's centre lies outside).
inline double window_share(double centre, double sd, RiseWindow w) {
  if (w.empty()) return 0.0;
  if (w.lo <= 0.0 && w.hi >= pi_hi) return 1.0;
  const double all = normal_mass(-centre / sd, (pi_hi - centre) / sd);
  return all > 0.0 ? normal_mass((w.lo - centre) / sd, (w.hi - centre) / sd) / all : 0.0;
}

/// f(z, w) at quadrature nodes over [z_lo, z_hi], w the node's weight times the standard normal's
/// density at z (unnormalised: exp(-z^2 / 2)), for integrands that vanish below z_cut (the speed that
/// cannot rise at any angle) and grow as sqrt(z - z_cut) above it: there the nodes are placed in
/// t = sqrt(z - z_cut), where the integrand is smooth. z_lo and z_hi are clipped to +-9 (the normal's
/// mass beyond is below 2e-19).
template <typename F>
void for_each_z_node(double z_lo, double z_hi, double z_cut, F&& f) {
  // Two panels of 20 Gauss-Legendre nodes: every moment of the shipped models within 2.8e-9 of 16
  // panels, and the fit's values and standard errors within 1e-4 of a standard error and 1.5e-4 of
  // theirs with 4, 8 and 16 (docs/performance.md).
  constexpr int panels = 2;
  const double lo = std::fmax(z_lo, -9.0), hi = std::fmin(z_hi, 9.0);
  if (z_cut <= lo) {
    if (lo < hi) integrate(lo, hi, panels, [&](double z, double w) { f(z, w * std::exp(-0.5 * z * z)); });
    return;
  }
  if (z_cut >= hi) return;
  integrate(0.0, std::sqrt(hi - z_cut), panels, [&](double t, double w) {
    const double z = z_cut + t * t;
    f(z, 2.0 * t * w * std::exp(-0.5 * z * z));
  });
}

/// A (magnitude, angle) pair of the kind above for z in [z_lo, z_hi]; z_cut where the magnitude, a
/// speed when there is a cut, equals min_vz (below it nothing rises).
struct RisingPair {
  double z_lo, z_hi, z_cut;
  double angle_centre, angle_sd, rho;
  double min_vz;
  double angle_centre_given(double z) const { return angle_centre + rho * angle_sd * z; }
  double angle_sd_given_z() const { return angle_sd * std::sqrt(1.0 - rho * rho); }
};

/// An ejectum's (speed, angle) as a pair, x(z) = exp(ln_speed + ln_speed_sd z); angles in radians.
inline RisingPair ejectum_pair(double ln_speed, double ln_speed_sd, double angle, double angle_sd, double rho,
                               double min_vz) {
  const double z_cut = min_vz > 0.0 ? (std::log(min_vz) - ln_speed) / ln_speed_sd : -HUGE_VAL;
  return {-HUGE_VAL, HUGE_VAL, z_cut, angle, angle_sd, rho, min_vz};
}

/// The integral of the density of the pair's draws that rise over z from z_lo to `upto`, in the
/// unnormalised weights of for_each_z_node (the probability transform of x given that it rose is
/// rising_integral(upto) over rising_integral(z_hi)); rising_fraction, the share of draws that rise.
template <typename X>
double rising_integral(const RisingPair& p, X&& x_of, double upto) {
  const double sd = p.angle_sd_given_z();
  double sum = 0.0;
  for_each_z_node(p.z_lo, std::fmin(p.z_hi, upto), p.z_cut, [&](double z, double w) {
    sum += w * window_share(p.angle_centre_given(z), sd, rise_window(x_of(z), p.min_vz));
  });
  return sum;
}

template <typename X>
double rising_fraction(const RisingPair& p, X&& x_of) {
  constexpr double sqrt_2pi = 2.50662827463100050242;
  const double all = normal_mass(p.z_lo, p.z_hi) * sqrt_2pi;
  return all > 0.0 ? rising_integral(p, x_of, p.z_hi) / all : 0.0;
}

}  // namespace splash::detail

#endif
