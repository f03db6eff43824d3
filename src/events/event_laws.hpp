// Where a model's [distributions] put their centres for one impact: shared by the sampler (event.cpp)
// and the moments (moments.cpp), so that both describe the same families.
#ifndef SPLASH_SRC_EVENT_LAWS_HPP
#define SPLASH_SRC_EVENT_LAWS_HPP

#include "elementary.hpp"
#include "family_kinds.hpp"
#include "laws/law_kernels.hpp"
#include "model/model_impl.hpp"
#include "validate.hpp"

#include <cmath>

namespace splash::detail {

constexpr double radians_per_degree = half_pi / 90.0;

/// How many times the sampler draws again an ejectum that would exceed what the impact left (the
/// energy, or COMSALT's summed speeds) before the event ejects no more: COMSALT's moments follow it
/// (comsalt_bound.hpp), since its bound binds at every saltation speed.
constexpr int energy_redraws = 16;

/// E[X^k], k = 1..4, of a normal(mu, sigma) truncated to [lo, hi] (sigma > 0, lo < hi, both finite),
/// by the recurrence m_k = mu m_(k-1) + (k-1) sigma^2 m_(k-2) + sigma (lo^(k-1) phi(a) - hi^(k-1) phi(b)) / Z
/// (a, b the standardised ends, Z their mass). Closed forms on erfc and exp: the sampler needs m2 at
/// every impact, where Boost.Math's truncated moments (distributions.cpp) would cost several times more.
struct TruncatedMoments {
  double m1, m2, m3, m4;
};
inline TruncatedMoments truncated_moments_of_ends(double mu, double sigma, double lo, double hi, double phi_a,
                                                  double phi_b, double mass) {
  const double ea = sigma * phi_a / mass, eb = sigma * phi_b / mass;  // the ends' terms, lo^(k-1) and hi^(k-1) apart
  const double m1 = mu + ea - eb;
  const double m2 = mu * m1 + sigma * sigma + lo * ea - hi * eb;
  const double m3 = mu * m2 + 2.0 * sigma * sigma * m1 + lo * lo * ea - hi * hi * eb;
  const double m4 = mu * m3 + 3.0 * sigma * sigma * m2 + lo * lo * lo * ea - hi * hi * hi * eb;
  return {m1, m2, m3, m4};
}

/// With the lower end's terms known (`lower` = normal_end(a), a <= 0).
inline TruncatedMoments truncated_normal_moments(double mu, double sigma, double lo, double hi, NormalEnd lower) {
  const NormalEnd upper = normal_end((hi - mu) / sigma);
  return truncated_moments_of_ends(mu, sigma, lo, hi, lower.density, upper.density, upper.cdf - lower.cdf);
}

inline TruncatedMoments truncated_normal_moments(double mu, double sigma, double lo, double hi) {
  const double a = (lo - mu) / sigma;
  if (a <= 0.0) return truncated_normal_moments(mu, sigma, lo, hi, normal_end(a));
  // Both ends in the upper tail: the mass from 1 - Phi, by the ends mirrored, keeps its digits.
  const NormalEnd la = normal_end(-a), lb = normal_end(-(hi - mu) / sigma);
  return truncated_moments_of_ends(mu, sigma, lo, hi, la.density, lb.density, la.cdf - lb.cdf);
}

/// The families' parameters at one impact (angles in radians).
struct ImpactCentres {
  double rebound_probability;
  double e_mean;  ///< the parent normal's centre, Eq. 8 (clipped to [0, 1] where a fit extrapolates)
  double e_sd;
  TruncatedMoments e;  ///< E[e^k] of the truncated normal (e_mean^k when e_sd = 0)
  /// E[1 - e^2] over the event, the no-rebound events counting 1 (the impactor's energy all left in
  /// the bed): the count's mean is N_ej (1 - e^2) / energy_left_mean, so that its mean stays N_ej.
  double energy_left_mean;
  double rebound_angle;
  double rebound_angle_sd;
  double ln_speed;
  double ejection_angle;
  double ejection_angle_sd;
};

inline double predict(const LinearPredictor& p, double ln_fr, double sin_theta, double chi) {
  return p.c0 + p.c_ln_fr * ln_fr + p.c_sin * sin_theta + p.c_cohesion * chi;
}

/// For a model with distributions and an impact with Fr > 0 and theta in (0, pi/2] on a bed of
/// covariates `bed`: e is the bed's (Eq. 8 less the bonds' energy, ReboundLaw).
inline ImpactCentres impact_centres(const ModelData& model, double fr, double theta, const BedCovariates& bed) {
  const EventLaws& laws = *model.event_laws();
  const double ln_fr = std::log(fr);
  const double s = sin_impact_angle(theta);
  const double e = std::fmin(1.0, std::fmax(0.0, restitution_bonded(model.rebound, s, fr, bed.bond)));
  ImpactCentres c;
  c.rebound_probability = 1.0 / (1.0 + std::exp(-predict(laws.rebound_logit, ln_fr, s, bed.chi)));
  c.e_mean = e;
  c.e_sd = laws.e_cv * e;
  c.e = c.e_sd > 0.0 ? truncated_normal_moments(c.e_mean, c.e_sd, 0.0, 1.0, model.e_floor)
                     : TruncatedMoments{e, e * e, e * e * e, e * e * e * e};
  c.energy_left_mean = c.rebound_probability * (1.0 - c.e.m2) + (1.0 - c.rebound_probability);
  c.rebound_angle = predict(laws.rebound_angle_deg, ln_fr, s, bed.chi) * radians_per_degree;
  c.rebound_angle_sd = laws.rebound_angle_sd_deg * radians_per_degree;
  c.ln_speed = predict(laws.ln_speed, ln_fr, s, bed.chi);
  c.ejection_angle = predict(laws.ejection_angle_deg, ln_fr, s, bed.chi) * radians_per_degree;
  c.ejection_angle_sd = laws.ejection_angle_sd_deg * radians_per_degree;
  return c;
}

/// Throws Error for a model that gives means only.
inline void require_distributions(const Model::Impl& impl) {
  if (!impl.data.has_distributions()) {
    throw Error("model '" + impl.data.name +
                "' gives means only (no [distributions] section), so it cannot sample or give moments; models "
                "with distributions: see `splash models`");
  }
}

}  // namespace splash::detail

#endif
