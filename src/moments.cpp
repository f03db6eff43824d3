// Moments of the splash event (Bed::moments): closed forms where the families have them (the count,
// the log-normal speed, e's truncated normal), Gauss-Legendre quadrature (Boost.Math's nodes) where they do not (the
// truncated angles, the speed-angle correlation, an average over impact speeds).
//
// Each impact's moments are first gathered as raw moments E[X], E[X^2] with the weight that averages
// them over impacts: the rebound probability for rebound quantities, the mean ejecta count for
// quantities per ejected grain.
#include <splash/model.hpp>

#include "event_laws.hpp"
#include "model_impl.hpp"
#include "validate.hpp"

#include <boost/math/quadrature/gauss.hpp>

#include <cmath>

namespace splash {
namespace {

using Rule = boost::math::quadrature::gauss<double, 20>;

/// sum over Gauss-Legendre nodes x (weights w) on [a, b] cut in `panels` equal panels of f(x, w).
template <typename F>
void integrate(double a, double b, int panels, F&& f) {
  const double h = (b - a) / panels;
  const auto& x = Rule::abscissa();
  const auto& w = Rule::weights();
  for (int k = 0; k < panels; ++k) {
    const double centre = a + (k + 0.5) * h, half = 0.5 * h;
    for (std::size_t i = 0; i < x.size(); ++i) {
      f(centre - half * x[i], half * w[i]);
      f(centre + half * x[i], half * w[i]);
    }
  }
}

/// E[X], E[X^2] of one quantity.
struct Raw {
  double m1 = 0.0, m2 = 0.0;
  void add(const Raw& r, double weight) {
    m1 += weight * r.m1;
    m2 += weight * r.m2;
  }
  void scale(double s) {
    m1 *= s;
    m2 *= s;
  }
  Moment moment() const { return {m1, std::fmax(0.0, m2 - m1 * m1)}; }
};

/// Expectations of an angle under a normal truncated to (0, pi): the angle and its cosine and sine.
struct AngleRaw {
  Raw angle, cos, sin;
  void add(const AngleRaw& r, double weight) {
    angle.add(r.angle, weight);
    cos.add(r.cos, weight);
    sin.add(r.sin, weight);
  }
};

/// Truncated to (0, pi); the quadrature spans the normal's mass within 9 sd, which holds all but 2e-19.
AngleRaw truncated_angle(double mu, double sd) {
  const double lo = std::fmax(0.0, mu - 9.0 * sd), hi = std::fmin(detail::pi_hi, mu + 9.0 * sd);
  AngleRaw r;
  if (lo >= hi) {  // all of the mass beyond one end: the truncated normal sits on that end
    const double a = mu <= 0.0 ? 0.0 : detail::pi_hi;
    r.angle = {a, a * a};
    r.cos = {std::cos(a), std::cos(a) * std::cos(a)};
    r.sin = {0.0, 0.0};
    return r;
  }
  double mass = 0.0;
  integrate(lo, hi, 4, [&](double a, double w) {
    const double z = (a - mu) / sd;
    const double density = w * std::exp(-0.5 * z * z);
    const double c = std::cos(a), s = std::sin(a);
    mass += density;
    r.angle.add({a, a * a}, density);
    r.cos.add({c, c * c}, density);
    r.sin.add({s, s * s}, density);
  });
  r.angle.scale(1.0 / mass);
  r.cos.scale(1.0 / mass);
  r.sin.scale(1.0 / mass);
  return r;
}

/// A quantity x(z) of a standard normal z restricted to [z_lo, z_hi], and an angle correlated with z:
/// angle | z normal(mu + rho sd z, sd sqrt(1 - rho^2)) truncated to (0, pi) (event.hpp's rebound and
/// ejecta). Raw moments of the angle and of x cos(angle), x sin(angle) (x's own are closed forms).
struct CorrelatedRaw {
  Raw x_cos, x_sin;
  AngleRaw angle;
};

template <typename X>
CorrelatedRaw correlated(double z_lo, double z_hi, X&& x_of, double mu, double sd, double rho) {
  CorrelatedRaw r;
  const double sd_given_z = sd * std::sqrt(1.0 - rho * rho);
  double mass = 0.0;
  integrate(std::fmax(z_lo, -9.0), std::fmin(z_hi, 9.0), 8, [&](double z, double w) {
    const double density = w * std::exp(-0.5 * z * z);
    const double x = x_of(z);
    const AngleRaw a = truncated_angle(mu + rho * sd * z, sd_given_z);
    mass += density;
    r.angle.add(a, density);
    r.x_cos.add({x * a.cos.m1, x * x * a.cos.m2}, density);
    r.x_sin.add({x * a.sin.m1, x * x * a.sin.m2}, density);
  });
  for (Raw* q : {&r.x_cos, &r.x_sin, &r.angle.angle, &r.angle.cos, &r.angle.sin}) q->scale(1.0 / mass);
  return r;
}

/// Raw moments of one impact, each with the weight that averages it over impacts.
struct ImpactRaw {
  double probability = 0.0;  // weight of the rebound quantities
  Raw e, rebound_vx, rebound_vz;
  AngleRaw rebound_angle;
  Raw count;
  double count_mean = 0.0;  // weight of the per-grain quantities
  Raw speed, ejection_vx, ejection_vz;
  AngleRaw ejection_angle;
  double fr = 0.0, fr_cos = 0.0, fr_sin = 0.0, energy_in = 0.0, energy_out = 0.0;
  double momentum_out_x = 0.0, momentum_out_z = 0.0;
};

ImpactRaw impact_raw(const detail::ModelData& model, double chi, double fr, double theta, double n_mean) {
  ImpactRaw r;
  r.fr = fr;
  r.fr_cos = fr * std::cos(theta);
  r.fr_sin = fr * std::sin(theta);
  r.energy_in = fr * fr;
  if (fr == 0.0) return r;
  const EventLaws& laws = *model.distributions;
  const detail::ImpactCentres c = detail::impact_centres(model, fr, theta, chi);

  // Rebound: e = e_mean + e_sd z on [0, 1] (its moments closed forms), its angle correlated with z.
  r.probability = c.rebound_probability;
  r.e = {c.e.m1, c.e.m2};
  if (c.e_sd > 0.0) {
    const CorrelatedRaw reb = correlated(
        -c.e_mean / c.e_sd, (1.0 - c.e_mean) / c.e_sd, [&](double z) { return c.e_mean + c.e_sd * z; },
        c.rebound_angle, c.rebound_angle_sd, laws.e_angle_correlation);
    r.rebound_angle = reb.angle;
    r.rebound_vx = reb.x_cos;
    r.rebound_vz = reb.x_sin;
  } else {  // e fixed: the angle is its own truncated normal
    r.rebound_angle = truncated_angle(c.rebound_angle, c.rebound_angle_sd);
    r.rebound_vx = {c.e_mean * r.rebound_angle.cos.m1, r.e.m2 * r.rebound_angle.cos.m2};
    r.rebound_vz = {c.e_mean * r.rebound_angle.sin.m1, r.e.m2 * r.rebound_angle.sin.m2};
  }
  r.rebound_vx.m1 *= fr;
  r.rebound_vx.m2 *= fr * fr;
  r.rebound_vz.m1 *= fr;
  r.rebound_vz.m2 *= fr * fr;

  // Count: given the event's energy left in the bed (1 - e^2, or 1 without a rebound) its mean is
  // lambda = N_ej (1 - e^2) / E[1 - e^2]; E[N^2] = E[lambda] + E[lambda^2] (1 + 1/k for the negative
  // binomial).
  const double p = c.rebound_probability;
  const double left2 = p * (1.0 - 2.0 * c.e.m2 + c.e.m4) + (1.0 - p);  // E[(1 - e^2)^2]
  const double lambda2 = c.energy_left_mean > 0.0 ? n_mean * n_mean * left2 / (c.energy_left_mean * c.energy_left_mean)
                                                  : n_mean * n_mean;
  const double dispersion = laws.count == CountFamily::negative_binomial ? 1.0 + 1.0 / laws.count_shape : 1.0;
  r.count = {n_mean, n_mean + lambda2 * dispersion};
  r.count_mean = n_mean;

  // An ejectum: ln(speed) = mu + sigma z, the angle correlated with z (event.hpp). Its speed moments
  // are the log-normal's closed forms.
  const double sigma = laws.ln_speed_sd;
  r.speed = {std::exp(c.ln_speed + 0.5 * sigma * sigma), std::exp(2.0 * c.ln_speed + 2.0 * sigma * sigma)};
  const CorrelatedRaw ej = correlated(
      -HUGE_VAL, HUGE_VAL, [&](double z) { return std::exp(c.ln_speed + sigma * z); }, c.ejection_angle,
      c.ejection_angle_sd, laws.speed_angle_correlation);
  r.ejection_angle = ej.angle;
  r.ejection_vx = ej.x_cos;
  r.ejection_vz = ej.x_sin;

  r.energy_out = r.probability * fr * fr * r.e.m2 + n_mean * r.speed.m2;
  r.momentum_out_x = r.probability * r.rebound_vx.m1 + n_mean * r.ejection_vx.m1;
  r.momentum_out_z = r.probability * r.rebound_vz.m1 + n_mean * r.ejection_vz.m1;
  return r;
}

/// Accumulates impacts with weights (a quadrature over impact speeds), then gives their moments.
struct Average {
  double weight = 0.0, probability = 0.0, count_mean = 0.0;
  ImpactRaw sum;
  void add(const ImpactRaw& r, double w) {
    weight += w;
    const double wp = w * r.probability, wn = w * r.count_mean;
    probability += wp;
    count_mean += wn;
    sum.e.add(r.e, wp);
    sum.rebound_angle.add(r.rebound_angle, wp);
    sum.rebound_vx.add(r.rebound_vx, wp);
    sum.rebound_vz.add(r.rebound_vz, wp);
    sum.count.add(r.count, w);
    sum.speed.add(r.speed, wn);
    sum.ejection_angle.add(r.ejection_angle, wn);
    sum.ejection_vx.add(r.ejection_vx, wn);
    sum.ejection_vz.add(r.ejection_vz, wn);
    sum.fr_cos += w * r.fr_cos;
    sum.fr_sin += w * r.fr_sin;
    sum.energy_in += w * r.energy_in;
    sum.energy_out += w * r.energy_out;
    sum.momentum_out_x += w * r.momentum_out_x;
    sum.momentum_out_z += w * r.momentum_out_z;
  }
  EventMoments moments() const {
    auto per = [](Raw r, double total) {
      if (total > 0.0) r.scale(1.0 / total);
      return r.moment();
    };
    EventMoments m;
    m.rebound_probability = probability / weight;
    m.e = per(sum.e, probability);
    m.rebound_angle = per(sum.rebound_angle.angle, probability);
    m.rebound_vx = per(sum.rebound_vx, probability);
    m.rebound_vz = per(sum.rebound_vz, probability);
    m.ejecta_count = per(sum.count, weight);
    m.ejection_speed = per(sum.speed, count_mean);
    m.ejection_angle = per(sum.ejection_angle.angle, count_mean);
    m.ejection_vx = per(sum.ejection_vx, count_mean);
    m.ejection_vz = per(sum.ejection_vz, count_mean);
    m.ejecta_vz_flux = m.ejecta_count.mean * m.ejection_vz.mean;
    m.energy_ratio = sum.energy_in > 0.0 ? sum.energy_out / sum.energy_in : 0.0;
    m.momentum_in = {sum.fr_cos / weight, -sum.fr_sin / weight};
    m.momentum_out = {sum.momentum_out_x / weight, sum.momentum_out_z / weight};
    return m;
  }
};

}  // namespace

EventMoments Bed::moments(double fr, double theta) const {
  detail::require_distributions(*model_);
  const double n_mean = ejecta(fr, theta).n_ej;  // checks the inputs and applies the range policy
  Average average;
  average.add(impact_raw(model_->data, chi_, fr, theta, n_mean), 1.0);
  return average.moments();
}

EventMoments Bed::moments(const ImpactSpeeds& fr, double theta) const {
  detail::require_distributions(*model_);
  Model(model_).rebound(theta);  // checks the angle and applies the range policy to it
  if (const auto* t = std::get_if<TruncatedNormal>(&fr); t && !(t->lo >= 0.0)) {
    detail::throw_invalid("TruncatedNormal.lo", -1, t->lo, "impact Froude numbers must be >= 0");
  }
  const auto cdf_of = [&](double x) { return std::visit([x](const auto& d) { return cdf(d, x); }, fr); };
  const auto quantile_of = [&](double u) { return std::visit([u](const auto& d) { return quantile(d, u); }, fr); };
  cdf_of(0.0);  // checks the family's parameters, naming the bad one
  // Integrate over the probability u = F(Fr) in (0, 1), cut at the bed's threshold where N_ej has its
  // kink, so that each piece is smooth and Gauss-Legendre converges fast.
  const double u_c = cdf_of(fr_c_);
  Average average;
  for (const auto& [a, b] : {std::pair{0.0, u_c}, std::pair{u_c, 1.0}}) {
    if (b <= a) continue;
    integrate(a, b, 8, [&](double u, double w) {
      const double f = quantile_of(u);
      // The tails of the speed distribution may leave the calibrated range: not an input error.
      const double n_mean = detail::evaluate_ejecta(model_->data, factors_, fr_c_, f, theta).n_ej;
      average.add(impact_raw(model_->data, chi_, f, theta, n_mean), w);
    });
  }
  return average.moments();
}

}  // namespace splash
