// Public law functions: validate the arguments, then evaluate the one copy of each formula in law_kernels.hpp.
#include <splash/errors.hpp>
#include <splash/event.hpp>
#include <splash/laws.hpp>

#include "elementary.hpp"
#include "law_kernels.hpp"
#include "validate.hpp"

#include <cmath>
#include <limits>

namespace splash {

double restitution_mean(const ReboundLaw& law, double theta) {
  detail::check_angle(theta);
  return detail::restitution(law, detail::sin_impact_angle(theta));
}

double vertical_restitution_mean(const ReboundLaw& law, double theta) {
  detail::check_angle(theta);
  return detail::vertical_restitution(law, detail::sin_impact_angle(theta));
}

double bond_covariate(const CohesionLaw& law, double co, double omega) {
  detail::check_cohesion(co);
  detail::check_liquid(omega);
  return detail::bond_covariate(co, omega, law.omega0);
}

namespace {
void check_bonded_rebound(const ReboundLaw& law, double theta, double fr, double x) {
  detail::check_angle(theta);
  detail::check_froude(fr);
  detail::check_non_negative(x, "X", "(a bond covariate)");
  if (!(law.bond_energy >= 0.0 && law.bond_energy <= 1e300)) {
    detail::throw_invalid("bond_energy", -1, law.bond_energy, "the bond energy must be finite and >= 0");
  }
  if (!(law.e_floor >= 0.0 && law.e_floor <= 1.0)) {
    detail::throw_invalid("e_floor", -1, law.e_floor, "the rebound's floor must be in [0, 1]");
  }
}
}  // namespace

double restitution_on_bed(const ReboundLaw& law, double theta, double fr, double x) {
  check_bonded_rebound(law, theta, fr, x);
  return detail::restitution_bonded(law, detail::sin_impact_angle(theta), fr, x);
}

double vertical_restitution_on_bed(const ReboundLaw& law, double theta, double fr, double x) {
  check_bonded_rebound(law, theta, fr, x);
  return detail::vertical_restitution_bonded(law, detail::sin_impact_angle(theta), fr, x);
}

double ejecta_slope_cohesionless(const EjectaLaw& law, double e) {
  if (!(e >= 0.0 && e <= 1.0)) detail::throw_invalid("e", -1, e, "a mean restitution coefficient must be in [0, 1]");
  return detail::slope_cohesionless(law, e);
}

double ejecta_mean_linear(double n0, double fr, double fr_c) {
  if (!(n0 >= 0.0 && n0 <= 1e300)) detail::throw_invalid("n0", -1, n0, "the ejecta slope must be finite and >= 0");
  detail::check_froude(fr);
  detail::check_non_negative(fr_c, "Fr_c", "(a threshold Froude number)");
  return detail::linear_ejecta(n0, fr, fr_c);
}

namespace {
void check_onset_terms(const EjectaLaw& law) {
  if (!(law.onset_width >= 0.0 && law.onset_width <= 1e300)) {
    detail::throw_invalid("onset_width", -1, law.onset_width, "the onset width must be finite and >= 0");
  }
  if (!(law.threshold_angle_exponent >= 0.0 && law.threshold_angle_exponent <= 1e300)) {
    detail::throw_invalid("threshold_angle_exponent", -1, law.threshold_angle_exponent, "gamma must be finite and >= 0");
  }
  if (!(std::fabs(law.cohesive_threshold_angle_shift) <= 1e300)) {
    detail::throw_invalid("cohesive_threshold_angle_shift", -1, law.cohesive_threshold_angle_shift, "kappa must be finite");
  }
  if (law.onset_scale != OnsetScale::threshold && law.onset_scale != OnsetScale::cohesionless_threshold) {
    detail::throw_invalid("onset_scale", -1, static_cast<double>(law.onset_scale), "not an OnsetScale");
  }
}

void check_restitution(double e) {
  if (!(e >= 0.0 && e <= 1.0)) detail::throw_invalid("e", -1, e, "a mean restitution coefficient must be in [0, 1]");
}

void check_threshold_factor(const CohesionFactors& bed) {
  if (!(bed.fr_c_factor >= 1.0 && bed.fr_c_factor <= 1e300)) {
    detail::throw_invalid("fr_c_factor", -1, bed.fr_c_factor, "a threshold's cohesion factor must be finite and >= 1");
  }
}
}  // namespace

double ejecta_mean(const EjectaLaw& law, double n0, double fr, double fr_c) {
  check_onset_terms(law);
  if (!(n0 >= 0.0 && n0 <= 1e300)) detail::throw_invalid("n0", -1, n0, "the ejecta slope must be finite and >= 0");
  detail::check_froude(fr);
  detail::check_non_negative(fr_c, "Fr_c", "(a threshold Froude number)");
  return detail::ejecta_with_onset(law, n0, fr, fr_c, fr_c);
}

double threshold_at_restitution(const EjectaLaw& law, double fr_c, double e) {
  check_onset_terms(law);
  check_restitution(e);
  detail::check_non_negative(fr_c, "Fr_c", "(a threshold Froude number)");
  return detail::threshold_at(law, fr_c, e);
}

namespace {
/// What threshold_on_bed and ejecta_mean_on_bed refuse alike.
void check_threshold_on_bed(const EjectaLaw& law, const CohesionFactors& bed, double e) {
  check_onset_terms(law);
  check_restitution(e);
  check_threshold_factor(bed);
  detail::check_non_negative(law.fr_c0, "Fr_c0", "(a threshold Froude number)");
}
}  // namespace

double threshold_on_bed(const EjectaLaw& law, const CohesionFactors& bed, double e) {
  check_threshold_on_bed(law, bed, e);
  return detail::threshold_on_bed(law, bed.fr_c_factor, e).threshold;
}

double ejecta_mean_on_bed(const EjectaLaw& law, const CohesionFactors& bed, double e, double fr) {
  check_threshold_on_bed(law, bed, e);
  detail::check_froude(fr);
  if (!(bed.n0_factor >= 0.0 && bed.n0_factor <= 1.0)) {
    detail::throw_invalid("n0_factor", -1, bed.n0_factor, "a slope's cohesion factor must be in [0, 1]");
  }
  const double n0 = detail::slope_cohesionless(law, e) * bed.n0_factor;
  const detail::BedThreshold at = detail::threshold_on_bed(law, bed.fr_c_factor, e);
  return detail::ejecta_with_onset(law, n0, fr, at.threshold, at.onset_reference);
}

double critical_cohesion_number(const CohesionLaw& law, double omega) {
  detail::check_liquid(omega);
  return detail::critical_cohesion(law, omega);
}

CohesionFactors cohesion_factors(const CohesionLaw& law, double co, double omega) {
  detail::check_cohesion(co);
  detail::check_liquid(omega);
  return detail::cohesion(law, co, omega);
}

double modified_froude(const CohesionFactors& factors, double fr) {
  detail::check_froude(fr);
  return fr * factors.n0_factor;
}

double bridge_volume(const EnergeticEstimate& est, double omega) {
  detail::check_liquid(omega);
  return detail::bridge_volume(est, omega);
}

double rupture_distance(double volume) {
  if (!(volume >= 0.0 && volume <= 1e300)) {
    detail::throw_invalid("V_l", -1, volume, "the bridge volume must be finite and >= 0 (in units of d^3)");
  }
  return std::cbrt(volume);
}

double energetic_critical_froude(const EnergeticEstimate& est, double co, double omega) {
  detail::check_cohesion(co);
  detail::check_liquid(omega);
  return est.fr_c0 * std::sqrt(1.0 + detail::bond_energy_ratio(est, co, omega));
}

double energetic_critical_cohesion(const EnergeticEstimate& est, double omega) {
  detail::check_liquid(omega);
  if (omega == 0.0) return std::numeric_limits<double>::infinity();
  const double xi = std::cbrt(detail::bridge_volume(est, omega));
  return 2.0 / (est.bonds * xi);
}

double cohesion_covariate(double co, double omega) {
  detail::check_cohesion(co);
  detail::check_liquid(omega);
  return std::log1p(detail::bond_energy_ratio(EnergeticEstimate{}, co, omega));
}

}  // namespace splash
