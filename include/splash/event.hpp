// Splash events: what one impact does, drawn from a model's [distributions] (docs/distributions.md).
//
// A Lagrangian saltation code needs, at every impact, whether the grain rebounds, its rebound
// velocity, and the velocities of the grains it ejects. A model's means (laws.hpp) fix the centres of
// these distributions; its [distributions] section fixes their shapes (this project's families below,
// or COMSALT's, ComsaltLaws, further down):
//   - rebound: a Bernoulli draw with logit P a linear predictor (below) of ln Fr, sin(theta) and the
//     bed's cohesion;
//   - rebound speed ratio e = |v_out| / |v_in|: normal with the mean of Eq. 8 and sd e_cv times that
//     mean, truncated to [0, 1] (a rebound never gains energy);
//   - rebound angle: normal with a linear predictor for its mean (degrees), correlated with e (a
//     grazing grain that keeps its speed keeps its direction), truncated to (0, 180) degrees (above 90:
//     thrown back against the impact's direction);
//   - ejecta count: Poisson or negative binomial; its mean over events is N_ej of Eqs. 10-11 and
//     22-23, and event by event it follows the energy the rebound left in the bed, N_ej (1 - e^2) /
//     E[1 - e^2] (Eq. 11 applied to each impact; no rebound leaves all of it);
//   - each ejectum: ln(speed) normal with a linear predictor for its mean; its angle normal with its
//     own, correlated with ln(speed) by rho, truncated to (0, 180) degrees; both together truncated to
//     the velocities that rise ejecta_rise diameters (the count is of grains that rise).
// Velocities are dimensionless, in units of sqrt(g d); x points along the impact's horizontal motion,
// z upwards. Every grain has the impactor's mass.
//
// Energy bound: an event never carries more kinetic energy than the impact brought,
// e^2 Fr^2 + sum of ejecta |v|^2 <= Fr^2. The rebound draws first; then each ejectum takes the next
// candidate drawn from its families that rises (the rise cut) and fits the energy left, passing over
// at most 16 that rise but do not fit and 64 in all, and if none fits the event ejects no more grains.
// Where the bound binds the ejecta count falls below its law; docs/distributions.md gives how often.
#ifndef SPLASH_EVENT_HPP
#define SPLASH_EVENT_HPP

#include <splash/distributions.hpp>
#include <splash/export.hpp>

#include <cstdint>
#include <variant>
#include <vector>

namespace splash {

/// value = c0 + c_ln_fr ln(Fr) + c_sin sin(theta) + c_cohesion chi: how a distribution's centre moves
/// with the impact and the bed, chi = cohesion_covariate(Co, Omega).
struct LinearPredictor {
  double c0 = 0.0;
  double c_ln_fr = 0.0;
  double c_sin = 0.0;
  double c_cohesion = 0.0;
};

/// chi = ln(1 + n xi Co / (2 d)), the bed's covariate in the predictors: Eq. 31's energy to break the
/// n = 2 liquid bonds of a surface grain over the dry threshold's (xi, the rupture distance, from
/// Omega by Eqs. 5 and 7 with rho_p / rho_l = 2.5 and 4 bridges per grain; EnergeticEstimate's
/// defaults). 0 on a dry bed (Co = 0 or Omega = 0). Throws Error for Co < 0 or Omega outside [0, 1).
SPLASH_API double cohesion_covariate(double co, double omega);

/// The count family of the ejecta number.
enum class CountFamily : std::int32_t {
  poisson = 0,           ///< variance = mean
  negative_binomial = 1  ///< variance = mean + mean^2 / shape (over-dispersed)
};

/// The [distributions] section of a model file (docs/model-format.md): the shapes around the means.
struct EventLaws {
  LinearPredictor rebound_logit;         ///< logit of the rebound probability
  double e_cv = 0.3;                     ///< sd of e over its mean (Eq. 8), > 0
  LinearPredictor rebound_angle_deg;     ///< centre of the rebound angle, degrees
  double rebound_angle_sd_deg = 30.0;    ///< its sd before truncation, degrees, > 0
  double e_angle_correlation = 0.0;      ///< correlation of e's parent normal and the angle, in (-1, 1)
  CountFamily count = CountFamily::poisson;
  double count_shape = 0.0;              ///< negative binomial shape k, > 0 (unused for Poisson)
  LinearPredictor ln_speed;              ///< centre of ln(ejection speed / sqrt(g d))
  double ln_speed_sd = 0.5;              ///< sd of ln(speed), > 0
  LinearPredictor ejection_angle_deg;    ///< centre of the ejection angle, degrees
  double ejection_angle_sd_deg = 30.0;   ///< its sd before truncation, degrees, > 0
  double speed_angle_correlation = 0.0;  ///< correlation of ln(speed) and angle, in (-1, 1)
  /// The rise cut: the height, in grain diameters, an ejectum must be able to rise to count (the DEM
  /// counts a grain once it rises 1 d): ejecta velocities have v_z >= sqrt(2 ejecta_rise) in units of
  /// sqrt(g d); the count, of grains that rise, keeps its law. 0: no cut. >= 0.
  double ejecta_rise = 0.0;
};

/// The COMSALT splash of Kok and Renno (2009) (docs/distributions.md): the [distributions] of a model
/// file with family = "kok-renno-2009", drawn instead of EventLaws' families. Every draw is independent
/// of the impact angle:
///   - rebound with probability p_max (1 - exp(-Fr / fr_scale)) (Anderson and Haff 1991);
///   - e = alpha_R = sqrt(X), X ~ normal(e_squared_mean, e_squared_sd) clipped to [e_squared_lo,
///     e_squared_hi] (values beyond an end are set to it);
///   - the rebound angle exponential with mean rebound_angle_mean_deg, clipped to [angle_lo_deg,
///     angle_hi_deg], independent of e;
///   - the ejecta count N_ej (the model's means laws, with its cohesion) rounded up with the probability
///     of its fractional part and down otherwise, independent of the rebound;
///   - each ejectum's speed exponential with mean ejection_speed_scale (1 - e) (e = 0 without a
///     rebound: the impactor's momentum not spent on its rebound goes to the ejecta), its angle
///     exponential with mean ejection_angle_mean_deg, clipped like the rebound's.
/// COMSALT's bound replaces the energy bound above: the speeds of the rebound and the ejecta sum to at
/// most the impact's (which bounds their energy too); an ejectum that does not fit is drawn again, at
/// most 16 times, and SplashEvent::energy_limited says when it was. There is no rise cut. Units as above.
struct ComsaltLaws {
  double rebound_probability_max = 0.96;  ///< p_max, in (0, 1]
  double rebound_fr_scale = 20.2;         ///< fr_scale, > 0: (1 m/s) / sqrt(g d), 20.2 at d = 250 um
  double e_squared_mean = 0.45;           ///< centre of alpha_R^2's normal
  double e_squared_sd = 0.22;             ///< its sd, > 0
  double e_squared_lo = 0.01;             ///< its clip, 0 <= lo < hi <= 1
  double e_squared_hi = 0.999;
  double rebound_angle_mean_deg = 40.0;   ///< > 0
  double ejection_angle_mean_deg = 50.0;  ///< > 0
  double angle_lo_deg = 1.0;              ///< both angles' clip, 0 <= lo < hi <= 180
  double angle_hi_deg = 179.0;
  double ejection_speed_scale = 20.0;     ///< sqrt(g d), > 0: 1 / (2.5 a) with a = 0.02 of N_ej = a Fr
  /// COMSALT's published code: an impact that does not rebound ejects nothing while the mean count
  /// N_ej is below one (its ejecta come from rebounding impacts only, whose speed left is smaller).
  /// Off, the count follows N_ej whatever the rebound. Model files: [distributions.ejecta] no_rebound_rule.
  bool no_rebound_rule = false;
};

/// A velocity in the impact's vertical plane, in units of sqrt(g d).
struct Velocity {
  double x = 0.0;  ///< along the impact's horizontal motion
  double z = 0.0;  ///< upwards
};

/// One splash event.
struct SplashEvent {
  bool rebound = false;
  double e = 0.0;                ///< |v_out| / |v_in| of the rebound, 0 without one
  Velocity rebound_velocity;     ///< zero without a rebound
  std::vector<Velocity> ejecta;  ///< one velocity per ejected grain
  /// The energy bound changed this event: a candidate ejectum that rose was passed over for it, or the
  /// ejecta stopped short (which the rise cut alone does with odds below 1e-11 an ejectum for the
  /// shipped models). For COMSALT's families, its summed-speed bound did (ComsaltLaws).
  bool energy_limited = false;
};

/// Many events in flat arrays (what a batched host call fills): event i's ejecta are
/// ejecta_vx/vz[ejecta_begin[i] .. ejecta_begin[i + 1]).
struct EventBatch {
  std::vector<std::uint8_t> rebound;
  std::vector<double> rebound_vx;
  std::vector<double> rebound_vz;
  std::vector<std::int64_t> ejecta_begin;  ///< n + 1 offsets, the first 0
  std::vector<double> ejecta_vx;
  std::vector<double> ejecta_vz;
  std::vector<std::uint8_t> energy_limited;  ///< 1 where the energy bound changed the event
  std::size_t size() const noexcept { return rebound.size(); }
  std::size_t ejecta_count(std::size_t i) const noexcept {
    return static_cast<std::size_t>(ejecta_begin[i + 1] - ejecta_begin[i]);
  }
};

/// Mean and variance of one quantity.
struct Moment {
  double mean = 0.0;
  double variance = 0.0;
};

/// Moments of the splash of one impact, of the families above without the energy bound (which moves
/// them by less than the sampling error wherever the bound rarely binds; docs/distributions.md).
/// Rebound quantities are conditional on a rebound; ejecta quantities are per ejected grain.
struct EventMoments {
  double rebound_probability = 0.0;
  Moment e;                  ///< |v_out| / |v_in|
  Moment rebound_angle;      ///< radians
  Moment rebound_vx;         ///< sqrt(g d)
  Moment rebound_vz;
  Moment ejecta_count;
  Moment ejection_speed;     ///< sqrt(g d)
  Moment ejection_angle;     ///< radians
  Moment ejection_vx;
  Moment ejection_vz;
  double ejecta_vz_flux = 0.0;  ///< E[sum of ejecta v_z] = E[N] E[v_z]: upward momentum of the ejecta, m sqrt(g d)
  double energy_ratio = 0.0;    ///< E[kinetic energy out] / kinetic energy in
  Velocity momentum_in;         ///< the impactor's momentum, m sqrt(g d): (Fr cos theta, -Fr sin theta)
  Velocity momentum_out;        ///< E[momentum of the rebound and the ejecta]; the difference went into the bed
};

/// What a continuum code integrates of the splash, per impact (one impact, or the mean over impacts whose
/// speeds follow a distribution), of the same families as EventMoments (before the energy bound): the
/// rebound and the ejecta apart, so that a code can route each to its own phase. Masses are the
/// impactor's, m (the ejecta's grains are counted at its mass, as the DEM's velocities are): velocities
/// in sqrt(g d), momenta in m sqrt(g d), kinetic energies (1/2 m |v|^2) in m g d. Horizontal components
/// along the impact's horizontal motion, vertical upwards.
struct SplashMeans {
  double rebound_probability = 0.0;
  Velocity rebound_velocity;  ///< mean velocity of a rebounding grain, given a rebound
  double ejecta_count = 0.0;  ///< mean number of ejected grains
  Velocity ejecta_velocity;   ///< mean velocity of an ejected grain
  Velocity rebound_momentum;  ///< the rebound's mean momentum per impact: rebound_probability * rebound_velocity
  Velocity ejecta_momentum;   ///< the ejecta's mean summed momentum per impact: ejecta_count * ejecta_velocity
  double rebound_energy = 0.0;  ///< the rebound's mean kinetic energy per impact, P E[|v|^2] / 2
  double ejecta_energy = 0.0;   ///< the ejecta's mean summed kinetic energy per impact, E[N] E[|v|^2] / 2
  Velocity impact_momentum;     ///< the impactor's mean momentum: (Fr cos theta, -Fr sin theta)
  double impact_energy = 0.0;   ///< the impactor's mean kinetic energy, E[Fr^2] / 2
};

/// The families an impact's event is drawn from, as values for pdf, cdf, quantile, mean and variance
/// (distributions.hpp): e; the rebound angle and the ejection angle as their parents' truncated
/// normals, in radians, before their correlations (given e, or the speed, the centre moves by rho sd z,
/// z the standardised e or ln speed, and the sd shrinks by sqrt(1 - rho^2)); the count with the mean
/// energy left in the bed, so its mean is N_ej; the ejection speed. The ejection speed and angle are
/// the families before the rise cut (EventLaws::ejecta_rise), which keeps the ejecta with
/// v_z >= min_ejecta_vz.
struct EventFamilies {
  double rebound_probability = 0.0;
  double min_ejecta_vz = 0.0;  ///< sqrt(2 ejecta_rise), sqrt(g d)
  TruncatedNormal e;
  TruncatedNormal rebound_angle;
  std::variant<Poisson, NegativeBinomial> count;
  LogNormal ejection_speed;
  TruncatedNormal ejection_angle;
};

/// The families a COMSALT event (ComsaltLaws) is drawn from at one impact, as values for pdf, cdf,
/// quantile, mean and variance (distributions.hpp): each before its clip (a draw beyond an end is set
/// to it, so the clipped family has point masses there), angles in radians.
struct ComsaltFamilies {
  double rebound_probability = 0.0;  ///< p_max (1 - exp(-Fr / fr_scale)), in [0, 1]
  Normal e_squared;              ///< X of e = sqrt(X), before the clip to [e_squared_lo, e_squared_hi]
  double e_squared_lo = 0.0, e_squared_hi = 1.0;
  Exponential rebound_angle;     ///< before the clip to [angle_lo, angle_hi]
  Exponential ejection_angle;    ///< the same clip
  double angle_lo = 0.0, angle_hi = 0.0;  ///< radians
  double ejecta_count_mean = 0.0;  ///< N_ej: the count is its floor or its ceiling
  double ejection_speed_scale = 0.0;  ///< sqrt(g d)
  /// The ejection speed of an event with restitution e (0 without a rebound; e < 1).
  Exponential ejection_speed(double e) const { return Exponential{ejection_speed_scale * (1.0 - e)}; }
};

/// A distribution of impact Froude numbers, as continuum codes assume (a truncated normal must have
/// lo >= 0): Bed::moments averages the event over it.
using ImpactSpeeds = std::variant<LogNormal, TruncatedNormal, Exponential>;

}  // namespace splash

#endif
