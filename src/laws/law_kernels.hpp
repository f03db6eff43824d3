// The formulas of the splash laws (Eqs. 7-11, 22-24, 31, and their smooth forms), once each, with no input checks: the public
// functions (laws.cpp) and the model's hot loops (model.cpp) validate first and then call these.
#ifndef SPLASH_LAWS_LAW_KERNELS_HPP
#define SPLASH_LAWS_LAW_KERNELS_HPP

#include <splash/laws.hpp>

#include <cmath>
#include <limits>
#include <numbers>

namespace splash::detail {

/// Eq. 8 in terms of sin(theta).
inline double restitution(const ReboundLaw& law, double sin_theta) { return law.A - law.B * sin_theta; }

/// Eq. 9 in terms of sin(theta).
inline double vertical_restitution(const ReboundLaw& law, double sin_theta) {
  return law.A_z / sin_theta - law.B_z;
}

/// The bond covariate X = Co (Omega / Omega0)^(1/3); 0 without bridges.
inline double bond_covariate(double co, double omega, double omega0) {
  return co > 0.0 && omega > 0.0 ? co * std::cbrt(omega / omega0) : 0.0;
}

/// Eq. 8 on a bed of bond covariate x: e^2 = e8^2 - c x / Fr^2, no lower than min(e8, e_floor)
/// (ReboundLaw); e8 itself where c x = 0, so that a dry bed and the paper's law keep Eq. 8 to the bit.
inline double restitution_bonded(const ReboundLaw& law, double sin_theta, double fr, double x) {
  const double e = restitution(law, sin_theta);
  const double loss = law.bond_energy * x;
  if (!(loss > 0.0)) return e;
  const double e2 = e * e - loss / (fr * fr);  // Fr = 0: -infinity, so the floor
  const double floor = e < law.e_floor ? e : law.e_floor;
  const double bonded = e2 > 0.0 ? std::sqrt(e2) : 0.0;
  return bonded > floor ? bonded : floor;
}

/// Eq. 9 on such a bed: scaled by e / e8, the rebound's direction kept.
inline double vertical_restitution_bonded(const ReboundLaw& law, double sin_theta, double fr, double x) {
  const double e8 = restitution(law, sin_theta), e_z = vertical_restitution(law, sin_theta);
  if (!(law.bond_energy * x > 0.0) || !(e8 > 0.0)) return e_z;
  return e_z * (restitution_bonded(law, sin_theta, fr, x) / e8);
}

/// Eq. 11. The energy fraction 1 - e^2 is clipped at zero: a fitted Eq. 8 extrapolated below its
/// calibrated angles may give e > 1, and a negative slope would mean negative ejecta.
inline double slope_cohesionless(const EjectaLaw& law, double e) {
  const double fraction = 1.0 - e * e;
  return law.alpha * (fraction > 0.0 ? fraction : 0.0);
}

/// Eq. 10: linear above the threshold, zero below. The select is on the excess, not on the product,
/// so that no floating-point operation is conditional and loops vectorise under -ftrapping-math.
inline double linear_ejecta(double n0, double fr, double fr_c) {
  const double excess = fr - fr_c;
  return n0 * (excess > 0.0 ? excess : 0.0);
}

/// The paper's law: a hinge at a threshold that does not depend on the angle.
inline bool is_hinge(const EjectaLaw& law) {
  return law.onset_width == 0.0 && law.threshold_angle_exponent == 0.0 && law.cohesive_threshold_angle_shift == 0.0;
}

/// ln(1 + e^y) without overflow, and without losing the small values far below 0.
inline double softplus(double y) { return (y > 0.0 ? y : 0.0) + std::log1p(std::exp(-std::fabs(y))); }

/// Eq. 10 with the law's onset (EjectaLaw) at the threshold fr_c, its width w times `reference` (fr_c
/// itself, or the cohesionless threshold: BedThreshold): the hinge for a zero width or a zero
/// threshold (nothing to smooth), else the smooth onset, exactly 0 at Fr = 0.
inline double ejecta_with_onset(const EjectaLaw& law, double n0, double fr, double fr_c, double reference) {
  const double w = law.onset_width;
  if (!(w > 0.0) || !(fr_c > 0.0) || !(reference > 0.0)) return linear_ejecta(n0, fr, fr_c);
  if (!(fr_c < std::numeric_limits<double>::infinity())) return 0.0;  // no energy left in the bed
  const double scale = w * reference;
  const double at_zero = reference == fr_c ? -1.0 / w : -fr_c / scale;  // the first keeps the older law's bits
  return n0 * scale * (softplus((fr - fr_c) / scale) - softplus(at_zero));
}

/// The threshold at an impact of mean restitution e: fr_c (1 - e^2)^-gamma, +infinity where the bed
/// takes no energy (the slope is then 0 too).
inline double threshold_at(const EjectaLaw& law, double fr_c, double e) {
  if (law.threshold_angle_exponent == 0.0) return fr_c;
  const double fraction = 1.0 - e * e;
  return fraction > 0.0 ? fr_c * std::pow(fraction, -law.threshold_angle_exponent) : std::numeric_limits<double>::infinity();
}

/// The threshold at an impact of mean restitution e on a bed whose cohesion raises Fr_c0 by f, and
/// what the onset's width is relative to there (EjectaLaw::onset_scale).
struct BedThreshold {
  double threshold;        ///< Fr_c0 [(1 - e^2)^-gamma + (f - 1) (1 - e^2)^(kappa - gamma)]
  double onset_reference;  ///< the threshold itself, or the cohesionless one Fr_c0 (1 - e^2)^-gamma
};

/// BedThreshold with (1 - e^2)^-gamma taken once for both: for kappa = 0 or a cohesionless bed the
/// threshold is threshold_at(Fr_c0 f) to the bit, and the cohesionless reference threshold_at(Fr_c0);
/// +infinity where the bed takes no energy and either exponent is in play.
inline BedThreshold threshold_on_bed(const EjectaLaw& law, double f, double e) {
  const double gamma = law.threshold_angle_exponent, kappa = law.cohesive_threshold_angle_shift;
  const bool bonds_own = kappa != 0.0 && f > 1.0, cohesionless_scale = law.onset_scale == OnsetScale::cohesionless_threshold;
  if (gamma == 0.0 && !bonds_own) {
    const double threshold = law.fr_c0 * f;
    return {threshold, cohesionless_scale ? law.fr_c0 : threshold};
  }
  const double fraction = 1.0 - e * e;
  constexpr double none = std::numeric_limits<double>::infinity();
  if (!(fraction > 0.0)) return {none, none};  // no energy left in the bed
  const double dry = std::pow(fraction, -gamma);
  const double threshold =
      bonds_own ? law.fr_c0 * (dry + (f - 1.0) * std::pow(fraction, kappa - gamma)) : (law.fr_c0 * f) * dry;
  return {threshold, cohesionless_scale ? law.fr_c0 * dry : threshold};
}

/// N0's critical cohesion number at Omega0: its own where the law gives one, else the law's one break.
inline double n0_break(const CohesionLaw& law) { return law.co_c0_n0 > 0.0 ? law.co_c0_n0 : law.co_c0; }

/// Eq. 24. A threshold that does not rise with Co (beta_frc = 0) leaves the break to N0's exponents
/// (and N0's own break); with neither, Co changes nothing: no break.
inline double critical_cohesion(const CohesionLaw& law, double omega) {
  if (law.form == CohesionForm::effective_gravity) return 0.0;
  if (omega <= 0.0) return std::numeric_limits<double>::infinity();
  if (law.beta_frc > 0.0) return law.co_c0 * std::pow(omega / law.omega0, -law.delta_frc / law.beta_frc);
  if (law.beta_n0 > 0.0) return n0_break(law) * std::pow(omega / law.omega0, -law.delta_n0 / law.beta_n0);
  return std::numeric_limits<double>::infinity();
}

/// Eqs. 22-23, each clipped at its cohesionless value so that it is continuous at its break, or joined
/// to it smoothly (CohesionForm::smooth_power_laws); or an effective gravity, whose Co need not come from liquid bridges (Omega does not enter).
inline CohesionFactors cohesion(const CohesionLaw& law, double co, double omega) {
  CohesionFactors out;
  if (law.form == CohesionForm::effective_gravity) {
    out.n0_factor = 1.0 / std::sqrt(1.0 + co);
    out.cohesive = co > 0.0;
    return out;
  }
  if (omega <= 0.0 || co <= 0.0) return out;  // no bridges, or no capillary force: cohesionless
  const double log_co = std::log(co / law.co_c0);
  const double log_omega = std::log(omega / law.omega0);
  if (law.form == CohesionForm::smooth_power_laws) {
    const double x_frc = std::exp(law.beta_frc * log_co + law.delta_frc * log_omega);
    const double x_n0 = std::exp(law.beta_n0 * std::log(co / n0_break(law)) + law.delta_n0 * log_omega);
    out.fr_c_factor = 1.0 + x_frc;
    out.n0_factor = 1.0 / (1.0 + x_n0);
    out.cohesive = true;
    return out;
  }
  const double rise = std::exp(law.beta_frc * log_co + law.delta_frc * log_omega);
  const bool same_law = law.beta_n0 == law.beta_frc && law.delta_n0 == law.delta_frc && n0_break(law) == law.co_c0;
  const double log_co_n0 = n0_break(law) == law.co_c0 ? log_co : std::log(co / n0_break(law));
  const double fall = same_law ? 1.0 / rise : std::exp(-(law.beta_n0 * log_co_n0 + law.delta_n0 * log_omega));
  out.fr_c_factor = rise > 1.0 ? rise : 1.0;
  out.n0_factor = fall < 1.0 ? fall : 1.0;
  out.cohesive = rise > 1.0 || fall < 1.0;
  return out;
}

/// Eq. 7 solved for V_l / d^3.
inline double bridge_volume(const EnergeticEstimate& est, double omega) {
  return omega * (std::numbers::pi / 6.0) * est.density_ratio / (0.5 * est.bridges_per_grain);
}

/// n xi Co / (2 d) of Eq. 31: the energy to break a surface grain's n bonds over the dry threshold's.
inline double bond_energy_ratio(const EnergeticEstimate& est, double co, double omega) {
  return est.bonds * std::cbrt(detail::bridge_volume(est, omega)) * co / 2.0;
}

}  // namespace splash::detail

#endif
