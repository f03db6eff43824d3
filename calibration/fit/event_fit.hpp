// The distributions of a splash event (include/splash/event.hpp) fitted to a campaign's per-impact and
// per-ejectum records by maximum likelihood: what `splash-calibrate fit` writes into a model's
// [distributions]. Each fit is the family the runtime samples, with the means of the model's own
// Eq. 8 (restitution) and Eq. 10 (ejecta count) where the runtime takes them from the laws:
//   rebound probability   logistic regression on [1, ln Fr, sin theta] (and the cohesion covariate
//                         chi of event.hpp when the records include cohesive beds: so below);
//   e                     normal of mean Eq. 8 and sd e_cv times it, truncated to [0, 1];
//   rebound angle         normal regression on [1, ln Fr, sin theta, z_e] truncated to (0, 180) deg,
//                         z_e = (e - Eq. 8) / (e_cv Eq. 8): its correlation with e;
//   ejecta count          Poisson or negative binomial (chosen by AIC) with each impact's mean
//                         N_point (1 - e^2) / mean of (1 - e^2) at its point: Eq. 11 event by event;
//   ln(ejection speed)    normal regression (least squares is its maximum likelihood);
//   ejection angle        normal regression on [1, ln Fr, sin theta, z] truncated to (0, 180) deg, z the
//                         ejectum's standardised ln(speed): the speed-angle correlation.
// The rise cut (EventLaws::ejecta_rise): the campaigns count an ejectum once its centre rose `rise` d;
// the cut draws what a launch with v_z >= sqrt(2 rise) gives. It is applied where at most 10 % of the
// DEM's ejecta were recorded slower (those are left out of the velocity fits); where more were (the wet
// beds': a grain still held by a liquid bridge when it crosses `rise` is recorded there, slowed by its
// rise, not at its launch) a launch cut would remove what the DEM counts, and there is none. With the cut,
// (ln speed, ejection angle) are fitted jointly to the ejecta that rose, their likelihood divided by
// the share of the impact's ejecta that rises.
// Goodness of fit: the Kolmogorov-Smirnov distance of the probability transforms F(x_i | impact_i)
// from the uniform, per quantity, and the counts' AIC with and without the energy conditioning.
#ifndef FIT_EVENT_FIT_HPP
#define FIT_EVENT_FIT_HPP

#include "results/records.hpp"

#include <splash/event.hpp>
#include <splash/model.hpp>
#include <splash/laws.hpp>

#include <array>
#include <map>
#include <string>
#include <vector>

namespace fit {

/// How well one fitted family describes its records.
struct GoodnessOfFit {
  std::string quantity;  ///< "e", "rebound_angle", "ln_speed", "ejection_angle"
  std::size_t n = 0;
  double ks_distance = 0.0;   ///< sup |empirical cdf - uniform| of the probability transforms
  double ks_critical = 0.0;   ///< its 5 % critical value, 1.36 / sqrt(n)
};

struct EventFit {
  splash::EventLaws laws;
  /// Whether the predictors have their cohesion term (the records include cohesive beds).
  bool cohesion_fitted = false;
  /// Standard errors (inverse Hessian of -ln L; least squares for ln(speed)).
  std::array<double, 4> rebound_logit_se{}, rebound_angle_se{}, ln_speed_se{}, ejection_angle_se{};
  double e_cv_se = 0.0, rebound_angle_sd_se = 0.0, count_shape_se = 0.0, ln_speed_sd_se = 0.0;
  double ejection_angle_sd_se = 0.0, correlation_se = 0.0, e_angle_correlation_se = 0.0;
  /// AIC of the counts (their point means are common to all three and left out).
  double aic_poisson = 0.0;             ///< Poisson, mean following the energy left (Eq. 11 per event)
  double aic_negative_binomial = 0.0;   ///< the same, negative binomial (+infinity if its shape runs off)
  double aic_poisson_point_mean = 0.0;  ///< Poisson with the point's mean for every impact
  /// Per (bed, theta, Fr) point, the family that describes the point's own records best by AIC among
  /// family_fit.hpp's candidates, and at how many points: the ejection speeds (points with >= 100
  /// ejecta; normal, log-normal, exponential) and the counts (points with ejecta; Poisson, negative
  /// binomial, each point's impacts pooled whatever their e). The evidence for the families chosen.
  std::map<std::string, int> speed_family_best, count_family_best;
  std::vector<GoodnessOfFit> goodness;
  std::size_t impacts = 0, rebounds = 0, ejecta = 0;
  /// Ejecta the DEM counted whose recorded velocity cannot rise `rise` d (left out of the velocity fits
  /// where the cut applies).
  std::size_t ejecta_outside_rise = 0;
};

/// A sampled splash event as a campaign record of an impact (fr, theta_deg, co, omega): what a DEM impact
/// would have recorded, so that model samples and DEM results are read, fitted and plotted alike.
results::ImpactRecord record_of_event(const splash::SplashEvent& event, double fr, double theta_deg, double co,
                                       double omega);

/// Fits the families to `records` with `rebound` the model's Eq. 8-9 law and the rise cut `rise`
/// (grain diameters: the campaigns' count, which the ejecta take where their records obey it; 0: none). Impacts are grouped into points by (Co, Omega, theta, Fr). Throws FitError with too few
/// rebounds or ejecta (30 each) or a negative rise.
EventFit fit_events(const std::vector<results::ImpactRecord>& records, const splash::ReboundLaw& rebound, double omega0,
                    double rise);

}  // namespace fit

#endif
