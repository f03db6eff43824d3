// The splash laws of Ralaiarisoa et al., Phys. Rev. E 105, 054902 (2022), as pure functions.
//
// Everything is dimensionless (see docs/theory.md): the impact Froude number Fr = V_i / sqrt(g d), the
// impact angle theta in radians measured from the horizontal, the cohesion number Co = F_c^max / (m g)
// (Eq. 6) and the liquid content Omega = liquid mass / solid mass, a fraction (Eq. 7; 0.01 = 1 %).
//
// Valid inputs: Fr in [0, 1e4], theta in [1e-6, pi/2], Co >= 0, Omega in [0, 1), all finite. Anything else throws
// splash::Error naming the argument, its value and the valid range. These functions know nothing of a
// model's calibrated range: splash::Model applies that policy.
#ifndef SPLASH_LAWS_HPP
#define SPLASH_LAWS_HPP

#include <splash/export.hpp>

#include <cstdint>

namespace splash {

/// Mean rebound of the incident grain, Eqs. 8-9: e = A - B sin(theta), e_z = A_z / sin(theta) - B_z.
/// A normal impact has e = e_z, which requires A - B = A_z - B_z.
///
/// On a wet bed a rebounding grain pays the energy of the bridges it breaks (docs/theory.md, "Rebound
/// on a wet bed"): with bond_energy = c > 0, e^2 = (A - B sin(theta))^2 - c X / Fr^2, floored at 0,
/// where X = Co (Omega / Omega0)^(1/3) is the bond covariate (bond_covariate: the Co and Omega
/// dependence of the bond energy of Eq. 31), and e_z scales with e (the rebound's direction kept).
/// The loss stops at e_floor: a grain that rebounds at all leaves with at least that mean e (or Eq. 8's,
/// if lower); one the bonds would hold below it is captured, which is the rebound probability's part
/// (docs/distributions.md). The paper's law has c = 0: Eqs. 8-9 on every bed.
struct ReboundLaw {
  double A = 0.87;
  double B = 0.72;
  double A_z = 0.30;
  double B_z = 0.15;
  double bond_energy = 0.0;  ///< c >= 0, dimensionless (an energy in units of m g d / 2 per unit X)
  double e_floor = 0.0;      ///< in [0, 1]: the least mean e the bonds' loss leaves a rebound; 0: none
};

/// What the smooth onset's width is relative to (EjectaLaw::onset_scale).
enum class OnsetScale : std::int32_t {
  threshold = 0,               ///< the bed's threshold at the impact's angle: cohesion widens the onset as it raises it
  cohesionless_threshold = 1,  ///< the cohesionless threshold at that angle, Fr_c0 (1 - e^2)^-gamma: cohesion moves the onset, not its width
};

/// Ejecta of a cohesionless bed, Eqs. 10-11: N_ej = N0(theta) (Fr - Fr_c0) above the threshold, zero below,
/// with N0 = alpha (1 - e(theta)^2), the fraction of the impact energy left in the bed. Optional terms
/// (docs/theory.md, "Smooth onset and angle-dependent threshold"), all 0 in the paper's law:
///   - a smooth onset of width w: N_ej = N0 Fr_c w [s((Fr/Fr_c - 1)/w) - s(-1/w)], s(y) = ln(1 + e^y),
///     which is 0 at Fr = 0, tends to the line N0 (Fr - Fr_c) - N0 Fr_c w s(-1/w) far above Fr_c and to
///     the hinge as w -> 0 (a DEM's N_ej(Fr) curves up into its line instead of breaking); with
///     OnsetScale::cohesionless_threshold, Fr_c w is w times the cohesionless threshold instead;
///   - a threshold that depends on the angle through the energy the bed takes: Fr_c is multiplied by
///     (1 - e(theta)^2)^-gamma (gamma = 1/2: a threshold on (1 - e^2) Fr^2);
///   - on a wet bed, whose cohesion raises Fr_c0 by the factor f (CohesionFactors::fr_c_factor), the
///     bonds' part of the threshold, Fr_c0 (f - 1), scaled by (1 - e^2)^(kappa - gamma) instead of
///     (1 - e^2)^-gamma: Fr_c = Fr_c0 [(1 - e^2)^-gamma + (f - 1) (1 - e^2)^(kappa - gamma)]. kappa > gamma:
///     the bonds hold steep impacts (most of their energy into the bed) longer than grazing ones.
struct EjectaLaw {
  double fr_c0 = 12.0;  ///< threshold Froude number of a dry bed (times (1 - e^2)^-gamma when gamma > 0)
  double alpha = 0.61;  ///< ejecta per unit Froude number per unit energy fraction
  double onset_width = 0.0;               ///< w >= 0, relative to onset_scale's threshold; 0: the hinge of Eq. 10
  double threshold_angle_exponent = 0.0;  ///< gamma >= 0; 0: a threshold that does not depend on the angle
  double cohesive_threshold_angle_shift = 0.0;  ///< kappa, finite; 0: the bonds' part scales as the rest
  OnsetScale onset_scale = OnsetScale::threshold;
};

/// The form of a cohesion law.
enum class CohesionForm : std::int32_t {
  power_laws = 0,        ///< Eqs. 22-24, the paper's (the fields of CohesionLaw below)
  /// Kok and Renno (2009, COMSALT): cohesion as an effective gravity g_eff = g (1 + Co), which scales
  /// the ejecta count by sqrt(g / g_eff): N0 = N0^(0) / sqrt(1 + Co), Fr_c = Fr_c0, at any Omega (Co,
  /// the bonding force over the weight, is COMSALT's 6 beta / (pi rho_p g d^2); docs/distributions.md).
  /// The power laws' fields are then unused.
  effective_gravity = 1,
  /// The power laws of Eqs. 22-23 joined smoothly to the cohesionless values instead of clipped at them
  /// (the fields of CohesionLaw below, with beta_frc, beta_n0 > 0): Fr_c = Fr_c0 (1 + X_F),
  /// N0 = N0^(0) / (1 + X_N), X_F = (Co/Co_c0)^beta_frc (Omega/Omega0)^delta_frc and X_N the same with
  /// N0's break and exponents. Far above a break each is the paper's power law; below it the factor
  /// tends to 1 as Co -> 0, and at the break it is 2 (or 1/2). On this project's DEM beds it predicts
  /// left-out beds better than the clipped form (docs/reproduction/sec4.md).
  smooth_power_laws = 2
};

/// Cohesion scalings, Eqs. 22-24 (combined form; Eqs. 13-14 and 20-21 are its one-variable cuts):
///   Fr_c = Fr_c0 (Co/Co_c0)^beta_frc (Omega/Omega0)^delta_frc
///   N0   = N0^(0) (Co/Co_c0_n0)^-beta_n0 (Omega/Omega0)^-delta_n0
/// each applied only where it exceeds (Fr_c) or falls below (N0) the cohesionless value, so each law is
/// continuous. With equal exponents and one break (the paper's form, co_c0_n0 = 0) both switch at
/// Co_c(Omega) = Co_c0 (Omega/Omega0)^(-delta/beta) (Eq. 24/30). Omega = 0 means no liquid bridges:
/// the cohesionless laws hold at any Co.
struct CohesionLaw {
  double co_c0 = 5.0;        ///< critical cohesion number at Omega0 (of both laws unless co_c0_n0 > 0)
  double omega0 = 0.01;      ///< reference liquid content (a fraction)
  double beta_frc = 0.4;     ///< Co exponent of Fr_c (beta1 of Eq. 13), >= 0
  double beta_n0 = 0.4;      ///< Co exponent of N0 (beta2 of Eq. 14)
  double delta_frc = 0.125;  ///< Omega exponent of Fr_c (delta1 of Eq. 20)
  double delta_n0 = 0.125;   ///< Omega exponent of N0 (delta2 of Eq. 21)
  /// N0's own critical cohesion number at Omega0, for beds whose slope and threshold break apart (this
  /// project's DEM: docs/reproduction/sec4.md); 0 (the default) or less means co_c0, the paper's single
  /// break. Dimensionless, like co_c0; model files require it > 0 where given.
  /// (Last, so that initialisers in the order above keep their meaning.)
  double co_c0_n0 = 0.0;
  CohesionForm form = CohesionForm::power_laws;
};

/// Inputs of the energetic threshold estimate, Eqs. 31-32 (bridge volume from Eq. 7).
struct EnergeticEstimate {
  double fr_c0 = 12.0;          ///< dry threshold Froude number
  double bonds = 2.0;           ///< n, liquid bonds broken to eject a surface grain (2 to 4)
  double density_ratio = 2.5;   ///< rho_p / rho_l (2500 / 1000 in the paper)
  double bridges_per_grain = 4; ///< N_l of Eq. 7 (mean coordination of a 2D packing)
};

/// How cohesion rescales the cohesionless ejecta law at one (Co, Omega).
struct CohesionFactors {
  double fr_c_factor = 1.0;  ///< Fr_c / Fr_c0, >= 1
  double n0_factor = 1.0;    ///< N0 / N0^(0), in (0, 1]
  bool cohesive = false;     ///< true when either law departs from the cohesionless one
};

/// Eq. 8, mean restitution coefficient |v_out| / |v_in|. theta in radians, [1e-6, pi/2].
SPLASH_API double restitution_mean(const ReboundLaw& law, double theta);

/// Eq. 9, mean vertical restitution coefficient v_out,z / |v_in,z|. theta in radians, [1e-6, pi/2].
SPLASH_API double vertical_restitution_mean(const ReboundLaw& law, double theta);

/// The bond covariate of a wet bed's rebound, X = Co (Omega / Omega0)^(1/3), with the reference liquid
/// content Omega0 of `law`; 0 where Co or Omega is 0 (no bridges). Throws Error for Co < 0, Omega outside
/// [0, 1) or non-finite values.
SPLASH_API double bond_covariate(const CohesionLaw& law, double co, double omega);

/// The mean restitution coefficient on a bed of bond covariate x >= 0 (ReboundLaw): Eq. 8 with the
/// bond energy taken from the rebound, sqrt(max(0, e^2 - c x / Fr^2)), no lower than min(e, e_floor);
/// Eq. 8 itself where c x = 0.
/// theta in radians, [1e-6, pi/2]; Fr in [0, 1e4] (at Fr = 0 with c x > 0: 0). Throws Error naming
/// the argument otherwise.
SPLASH_API double restitution_on_bed(const ReboundLaw& law, double theta, double fr, double x);

/// The mean vertical restitution coefficient on such a bed: Eq. 9 scaled by restitution_on_bed / Eq. 8
/// (Eq. 9 itself where c x = 0 or Eq. 8 is not positive). Same arguments and errors.
SPLASH_API double vertical_restitution_on_bed(const ReboundLaw& law, double theta, double fr, double x);

/// Eq. 11, N0 = alpha (1 - e^2) for a mean restitution e in [0, 1].
SPLASH_API double ejecta_slope_cohesionless(const EjectaLaw& law, double e);

/// Eq. 10, N_ej = n0 max(0, Fr - fr_c) for any slope n0 >= 0 and threshold fr_c >= 0.
SPLASH_API double ejecta_mean_linear(double n0, double fr, double fr_c);

/// Eq. 10 with the law's onset: the hinge of ejecta_mean_linear for onset_width = 0, else its smooth
/// onset (EjectaLaw) with its width relative to fr_c whatever the onset_scale (ejecta_mean_on_bed
/// applies it), in grains per impact. n0 >= 0 is the slope far above the threshold fr_c >= 0 (at the
/// impact's angle), fr >= 0. Throws Error naming the argument for a negative or non-finite n0, Fr
/// or Fr_c, or a law whose onset_width or threshold_angle_exponent is negative or non-finite.
SPLASH_API double ejecta_mean(const EjectaLaw& law, double n0, double fr, double fr_c);

/// The threshold at an impact of mean restitution e in [0, 1]: fr_c (1 - e^2)^-gamma (EjectaLaw);
/// fr_c itself for gamma = 0, +infinity at e = 1 with gamma > 0 (no energy left in the bed). The
/// cohesionless threshold for fr_c = Fr_c0, and a wet bed's for fr_c = Fr_c0 f where kappa = 0 (else
/// threshold_on_bed). Throws Error naming the argument for e outside [0, 1], a negative or non-finite
/// fr_c, or a law whose onset terms are negative or non-finite.
SPLASH_API double threshold_at_restitution(const EjectaLaw& law, double fr_c, double e);

/// The threshold at an impact of mean restitution e in [0, 1] on a bed of cohesion factors `bed`
/// (cohesion_factors): Fr_c0 [(1 - e^2)^-gamma + (f - 1) (1 - e^2)^(kappa - gamma)] (EjectaLaw), +infinity
/// at e = 1 where either exponent is negative. Same errors as threshold_at_restitution, and for a
/// fr_c_factor below 1 or non-finite.
SPLASH_API double threshold_on_bed(const EjectaLaw& law, const CohesionFactors& bed, double e);

/// The mean ejecta count of an impact of mean restitution e in [0, 1] (Eq. 8 at its angle) and
/// Froude number fr >= 0 on a bed of cohesion factors `bed`: N0 = alpha (1 - e^2) n0_factor, the
/// threshold of threshold_on_bed and the law's onset with its scale (EjectaLaw), in grains per impact.
/// Same errors as threshold_on_bed, and for fr (check as ejecta_mean) or an n0_factor outside [0, 1].
SPLASH_API double ejecta_mean_on_bed(const EjectaLaw& law, const CohesionFactors& bed, double e, double fr);

/// Eq. 24 (= Eq. 30 with the paper's exponents): Co_c(Omega) = Co_c0 (Omega/Omega0)^(-delta_frc/beta_frc),
/// the cohesion number above which Fr_c rises; +infinity at Omega = 0. With beta_frc = 0 (a threshold
/// that does not rise with Co) the break is N0's, delta_n0/beta_n0; with beta_n0 = 0 too, +infinity.
/// An effective gravity departs from the cohesionless law at any Co > 0: 0. For the smooth power laws
/// it is the same Co_c(Omega), where the threshold's factor is 2 rather than where it leaves 1.
SPLASH_API double critical_cohesion_number(const CohesionLaw& law, double omega);

/// Eqs. 22-23 (or their smooth form) as factors on the cohesionless Fr_c0 and N0^(0).
SPLASH_API CohesionFactors cohesion_factors(const CohesionLaw& law, double co, double omega);

/// Modified Froude number Fr* of Eqs. 15 and 26, defined so that N_ej = N0^(0) (Fr* - Fr_c0) (Eq. 25)
/// agrees with Eqs. 22-23: Fr* = Fr N0/N0^(0) = Fr (Co/Co_c0)^-beta (Omega/Omega0)^-delta in the cohesive
/// regime, Fr otherwise. The paper prints the exponents of Eqs. 15 and 26 with the opposite sign, which
/// would make cohesion raise the ejecta count; see docs/theory.md.
SPLASH_API double modified_froude(const CohesionFactors& factors, double fr);

/// Eq. 7 solved for the bridge volume: V_l / d^3 = Omega (pi/6) rho_p / ((N_l/2) rho_l).
SPLASH_API double bridge_volume(const EnergeticEstimate& est, double omega);

/// Eq. 5, rupture distance xi / d = (V_l / d^3)^(1/3).
SPLASH_API double rupture_distance(double bridge_volume);

/// Eq. 31 (first form), Fr_c = Fr_c0 sqrt(1 + n xi Co / (2 d)). The second form printed in the paper
/// drops the factor 1/2; this is the form consistent with Eq. 32.
SPLASH_API double energetic_critical_froude(const EnergeticEstimate& est, double co, double omega);

/// Eq. 32, Co_c = 2 d / (n xi) (about 1.2 Omega^(-1/3) for n = 2, rho_p/rho_l = 2.5); +infinity at Omega = 0.
SPLASH_API double energetic_critical_cohesion(const EnergeticEstimate& est, double omega);

}  // namespace splash

#endif
