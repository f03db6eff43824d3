#include "event_fit.hpp"

#include "impact_fits.hpp"  // sin_deg
#include "least_squares.hpp"
#include "family_fit.hpp"
#include "maximum_likelihood.hpp"
#include "rise_cut.hpp"  // src/internal: the runtime's rise cut, integrated as the moments integrate it

#include <splash/distributions.hpp>
#include <splash/laws.hpp>
#include <splash/units.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <tuple>

namespace fit {
namespace {

constexpr double inv_sqrt2 = 0.70710678118654752440;
/// The largest share of the ejecta recorded below the rise cut for the cut to apply to them.
constexpr double rise_cut_tolerance = 0.1;
using splash::detail::normal_mass;

/// ln pdf of normal(mu, sigma) truncated to [lo, hi] at x: the likelihoods' inner loop (every record at
/// every evaluation), so on erfc and log directly rather than through splash::pdf(TruncatedNormal).
double log_truncated_pdf(double x, double mu, double sigma, double lo, double hi) {
  const double z = (x - mu) / sigma;
  return -0.5 * z * z - std::log(sigma) - 0.91893853320467274178 - std::log(normal_mass((lo - mu) / sigma, (hi - mu) / sigma));
}

/// The probability transform of x under the runtime's own family, for the KS distances.
double truncated_cdf(double x, double mu, double sigma, double lo, double hi) {
  return splash::cdf(splash::TruncatedNormal{mu, sigma, lo, hi}, x);
}

/// The regressors of a linear predictor: [1, ln Fr, sin theta] and, when the records include cohesive
/// beds, the bed's cohesion covariate.
struct Regressors {
  bool cohesive = false;
  Eigen::Index size() const { return cohesive ? 4 : 3; }
  Eigen::RowVectorXd operator()(const results::ImpactRecord& r) const {
    Eigen::RowVectorXd x(size());
    x[0] = 1.0;
    x[1] = std::log(r.fr);
    x[2] = sin_deg(r.theta_deg);
    if (cohesive) x[3] = splash::cohesion_covariate(r.co, r.omega);
    return x;
  }
};

splash::LinearPredictor predictor(const Eigen::VectorXd& b, const Regressors& x) {
  return {b[0], b[1], b[2], x.cohesive ? b[3] : 0.0};
}

/// A predictor's coefficients as the regressors order them (the inverse of `predictor`).
Eigen::VectorXd coefficients_of(const splash::LinearPredictor& c, const Regressors& x) {
  Eigen::VectorXd v(x.size());
  v.head(3) << c.c0, c.c_ln_fr, c.c_sin;
  if (x.cohesive) v[3] = c.c_cohesion;
  return v;
}

std::array<double, 4> errors(const Eigen::VectorXd& se, const Regressors& x) {
  return {se[0], se[1], se[2], x.cohesive ? se[3] : 0.0};
}

GoodnessOfFit ks(const std::string& quantity, std::vector<double> u) {
  std::sort(u.begin(), u.end());
  double d = 0.0;
  const double n = static_cast<double>(u.size());
  for (std::size_t i = 0; i < u.size(); ++i) {
    d = std::max({d, std::abs((i + 1) / n - u[i]), std::abs(u[i] - i / n)});
  }
  return {quantity, u.size(), d, 1.36 / std::sqrt(n)};
}

/// A truncated-normal regression y ~ N(X b, sigma) on [lo, hi]: parameters b then ln sigma, started
/// from least squares.
LikelihoodFit truncated_regression(const Eigen::MatrixXd& x, const Eigen::VectorXd& y, double lo, double hi) {
  const Eigen::VectorXd b0 = x.colPivHouseholderQr().solve(y);
  const double s0 = std::sqrt((y - x * b0).squaredNorm() / static_cast<double>(y.size()));
  Eigen::VectorXd start(b0.size() + 1), step(b0.size() + 1);
  start << b0, std::log(s0);
  step.setConstant(0.1 * s0);
  step[step.size() - 1] = 0.1;
  const Eigen::Index k = b0.size();
  return maximise_likelihood(
      [&](const Eigen::VectorXd& p) {
        const double sigma = std::exp(p[k]);
        const Eigen::VectorXd mu = x * p.head(k);
        double nll = 0.0;
        for (Eigen::Index i = 0; i < y.size(); ++i) nll -= log_truncated_pdf(y[i], mu[i], sigma, lo, hi);
        return nll;
      },
      start, step);
}

/// The logistic regression of rebound on the covariates, by Newton's iterations (iteratively reweighted
/// least squares), with a weak ridge penalty ridge |b|^2 / 2: where every grain rebounds the
/// unpenalised maximum runs to infinity, and the penalty keeps it finite (P near 1, with finite
/// errors), while it moves paper-sec3-beds' coefficients by less than 2 % of their errors.
void fit_rebound_probability(const std::vector<results::ImpactRecord>& records, const Regressors& regressors,
                             EventFit& out) {
  const Eigen::Index k = regressors.size();
  Eigen::VectorXd b = Eigen::VectorXd::Zero(k);
  Eigen::MatrixXd information(k, k);
  for (int iteration = 0; iteration < 100; ++iteration) {
    constexpr double ridge = 0.01;
    information = ridge * Eigen::MatrixXd::Identity(k, k);
    Eigen::VectorXd score = -ridge * b;
    for (const auto& r : records) {
      const Eigen::VectorXd x = regressors(r).transpose();
      const double p = 1.0 / (1.0 + std::exp(-x.dot(b)));
      score += ((r.outcome.rebound ? 1.0 : 0.0) - p) * x;
      information += p * (1.0 - p) * x * x.transpose();
    }
    const Eigen::VectorXd delta = information.ldlt().solve(score);
    b += delta;
    if (delta.cwiseAbs().maxCoeff() < 1e-10) break;
  }
  out.laws.rebound_logit = predictor(b, regressors);
  out.rebound_logit_se = errors(information.inverse().diagonal().cwiseSqrt(), regressors);
}

/// The mean rebound the families are centred on: the bed's e at an impact (Eq. 8 less the bonds'
/// energy, of reference liquid content omega0), clipped to [1e-6, 1] as the runtime clips it.
struct ReboundCentre {
  splash::ReboundLaw law;
  double omega0;
  double operator()(const results::ImpactRecord& r) const {
    const double e = splash::restitution_on_bed(law, splash::radians(r.theta_deg), r.fr, bond_covariate_of(r, omega0));
    return std::fmin(1.0, std::fmax(1e-6, e));
  }
};

/// The rebounds a spread is fitted to: those the mean law lets rebound (a bed's e of at least 0.05).
/// Where the bonds' energy exceeds the impactor's the law captures it, and the few grains the DEM sees
/// crawl out of their bonds there are no sample of a spread about e = 0.
std::vector<const results::ImpactRecord*> rebounds_the_law_allows(const std::vector<const results::ImpactRecord*>& rebounds,
                                                                  const ReboundCentre& centre) {
  std::vector<const results::ImpactRecord*> out;
  for (const auto* r : rebounds) {
    if (centre(*r) >= 0.05) out.push_back(r);
  }
  return out;
}

void fit_restitution_spread(const std::vector<const results::ImpactRecord*>& rebounds, const ReboundCentre& centre,
                            EventFit& out) {
  // The centres do not depend on e_cv: once per rebound, not twice per rebound and likelihood call.
  std::vector<double> mean_e;
  mean_e.reserve(rebounds.size());
  for (const auto* r : rebounds) mean_e.push_back(centre(*r));
  const LikelihoodFit f = maximise_likelihood(
      [&](const Eigen::VectorXd& p) {
        const double cv = std::exp(p[0]);
        double nll = 0.0;
        for (std::size_t i = 0; i < rebounds.size(); ++i) {
          nll -= log_truncated_pdf(rebounds[i]->outcome.e, mean_e[i], cv * mean_e[i], 0.0, 1.0);
        }
        return nll;
      },
      Eigen::VectorXd::Constant(1, std::log(0.3)), Eigen::VectorXd::Constant(1, 0.1));
  out.laws.e_cv = std::exp(f.value[0]);
  out.e_cv_se = out.laws.e_cv * f.standard_error[0];
  std::vector<double> u;
  for (std::size_t i = 0; i < rebounds.size(); ++i) {
    u.push_back(truncated_cdf(rebounds[i]->outcome.e, mean_e[i], out.laws.e_cv * mean_e[i], 0.0, 1.0));
  }
  out.goodness.push_back(ks("e", std::move(u)));
}

/// An angle (degrees) ~ normal(X b + gamma z, tau) truncated to (0, 180), z a standardised normal the
/// angle is correlated with: gamma = rho s, tau = s sqrt(1 - rho^2).
struct CorrelatedAngle {
  splash::LinearPredictor centre;
  std::array<double, 4> centre_se{};
  double sd = 0.0, sd_se = 0.0, rho = 0.0, rho_se = 0.0;
};

/// The angle's law from a fit whose parameters from `first` on are the predictor's k coefficients,
/// gamma and ln tau (degrees).
CorrelatedAngle correlated_angle_of(const LikelihoodFit& f, Eigen::Index first, const Regressors& regressors) {
  const Eigen::Index k = regressors.size();
  const double gamma = f.value[first + k], tau = std::exp(f.value[first + k + 1]);
  CorrelatedAngle a;
  a.sd = std::hypot(gamma, tau);
  a.rho = gamma / a.sd;
  a.centre = predictor(f.value.segment(first, k), regressors);
  a.centre_se = errors(f.standard_error.segment(first, k), regressors);
  // The delta method from (gamma, ln tau) to s and rho.
  const Eigen::Matrix2d c = f.covariance.block(first + k, first + k, 2, 2);
  const double s3 = a.sd * a.sd * a.sd;
  const Eigen::Vector2d ds{gamma / a.sd, tau * tau / a.sd}, drho{tau * tau / s3, -gamma * tau * tau / s3};
  a.sd_se = std::sqrt(ds.dot(c * ds));
  a.rho_se = std::sqrt(drho.dot(c * drho));
  return a;
}

CorrelatedAngle fit_correlated_angle(const Eigen::MatrixXd& x, const Eigen::VectorXd& z, const Eigen::VectorXd& angle,
                                     const Regressors& regressors, const std::string& quantity, EventFit& out) {
  const Eigen::Index k = regressors.size(), n = x.rows();
  Eigen::MatrixXd xa(n, k + 1);
  xa << x, z;
  const LikelihoodFit f = truncated_regression(xa, angle, 0.0, 180.0);
  const CorrelatedAngle a = correlated_angle_of(f, 0, regressors);
  const double tau = std::exp(f.value[k + 1]);
  const Eigen::VectorXd mu = xa * f.value.head(k + 1);
  std::vector<double> u;
  for (Eigen::Index j = 0; j < n; ++j) u.push_back(truncated_cdf(angle[j], mu[j], tau, 0.0, 180.0));
  out.goodness.push_back(ks(quantity, std::move(u)));
  return a;
}

/// The rebound angle given e's standardised parent normal, (e - mean) / (e_cv mean).
void fit_rebound_angle(const std::vector<const results::ImpactRecord*>& rebounds, const ReboundCentre& centre,
                       const Regressors& regressors, EventFit& out) {
  const Eigen::Index n = static_cast<Eigen::Index>(rebounds.size());
  Eigen::MatrixXd x(n, regressors.size());
  Eigen::VectorXd z(n), angle(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    const results::ImpactRecord& r = *rebounds[static_cast<std::size_t>(i)];
    x.row(i) = regressors(r);
    const double mean = centre(r);
    z[i] = (r.outcome.e - mean) / (out.laws.e_cv * mean);
    angle[i] = r.outcome.rebound_angle_deg;
  }
  const CorrelatedAngle a = fit_correlated_angle(x, z, angle, regressors, "rebound_angle", out);
  out.laws.rebound_angle_deg = a.centre;
  out.rebound_angle_se = a.centre_se;
  out.laws.rebound_angle_sd_deg = a.sd;
  out.rebound_angle_sd_se = a.sd_se;
  out.laws.e_angle_correlation = a.rho;
  out.e_angle_correlation_se = a.rho_se;
}

void store_ejection_angle(const CorrelatedAngle& a, EventFit& out) {
  out.laws.ejection_angle_deg = a.centre;
  out.ejection_angle_se = a.centre_se;
  out.laws.ejection_angle_sd_deg = a.sd;
  out.ejection_angle_sd_se = a.sd_se;
  out.laws.speed_angle_correlation = a.rho;
  out.correlation_se = a.rho_se;
}

/// ln(speed) by least squares, then the angle given the standardised ln(speed).
void fit_ejecta_velocities(const std::vector<results::ImpactRecord>& records, const Regressors& regressors,
                           EventFit& out) {
  const Eigen::Index k = regressors.size();
  Eigen::Index n = 0;
  for (const auto& r : records) n += static_cast<Eigen::Index>(r.outcome.ejecta.size());
  Eigen::MatrixXd x(n, k);
  Eigen::VectorXd y(n), angle(n);
  Eigen::Index i = 0;
  for (const auto& r : records) {
    const Eigen::RowVectorXd row = regressors(r);
    for (const auto& ej : r.outcome.ejecta) {
      x.row(i) = row;
      y[i] = std::log(ej.speed);
      angle[i++] = ej.angle_deg;
    }
  }
  const Eigen::VectorXd b = x.colPivHouseholderQr().solve(y);
  const Eigen::VectorXd residual = y - x * b;
  const double sigma = std::sqrt(residual.squaredNorm() / static_cast<double>(n));
  const Eigen::MatrixXd covariance =
      (x.transpose() * x).inverse() * (residual.squaredNorm() / static_cast<double>(n - k));
  out.laws.ln_speed = predictor(b, regressors);
  out.ln_speed_se = errors(covariance.diagonal().cwiseSqrt(), regressors);
  out.laws.ln_speed_sd = sigma;
  out.ln_speed_sd_se = sigma / std::sqrt(2.0 * static_cast<double>(n));
  const Eigen::VectorXd z = residual / sigma;
  std::vector<double> u;
  for (Eigen::Index j = 0; j < n; ++j) u.push_back(0.5 * std::erfc(-z[j] * inv_sqrt2));
  out.goodness.push_back(ks("ln_speed", std::move(u)));

  const CorrelatedAngle a = fit_correlated_angle(x, z, angle, regressors, "ejection_angle", out);
  store_ejection_angle(a, out);
}

/// The records' impact points (Co, Omega, theta, Fr), each with its regressors: the rise cut's share
/// depends on the point only, so the likelihoods integrate it once a point.
struct ImpactPoints {
  std::vector<Eigen::RowVectorXd> x;
  std::map<std::tuple<double, double, double, double>, std::size_t> index;
  std::size_t of(const results::ImpactRecord& r, const Regressors& regressors) {
    const auto [it, added] = index.try_emplace({r.co, r.omega, r.theta_deg, r.fr}, x.size());
    if (added) x.push_back(regressors(r));
    return it->second;
  }
};

/// Replaces a quantity's goodness of fit.
void set_goodness(EventFit& out, GoodnessOfFit g) {
  for (auto& old : out.goodness) {
    if (old.quantity == g.quantity) {
      old = std::move(g);
      return;
    }
  }
  out.goodness.push_back(std::move(g));
}

/// The truncated normal's cdf on the angles (degrees) that rise at speed v.
double rising_angle_cdf(double angle, double mu, double sigma, double speed, double min_vz) {
  const splash::detail::RiseWindow w = splash::detail::rise_window(speed, min_vz);
  return truncated_cdf(angle, mu, sigma, splash::degrees(w.lo), splash::degrees(w.hi));
}

/// The ejecta that rose by the cut: their impact point, ln(speed) and angle (degrees).
struct RisenSample {
  std::vector<std::size_t> point;
  std::vector<double> value, angle;
};

/// The ejecta that rose by the cut, ln(speed) and the angle's law fitted together by maximum
/// likelihood: ln f(ln speed) + ln f(angle | speed) - ln M(point), M the share of the point's ejecta
/// that rise; started from the fit without the cut. Ejecta whose velocity cannot rise are left out.
void fit_rising_ejecta(const std::vector<results::ImpactRecord>& records, const Regressors& regressors, double min_vz,
                       EventFit& out) {
  ImpactPoints points;
  RisenSample sample;
  for (const auto& r : records) {
    for (const auto& ej : r.outcome.ejecta) {
      if (!(ej.vz >= min_vz)) continue;
      sample.point.push_back(points.of(r, regressors));
      sample.value.push_back(std::log(ej.speed));
      sample.angle.push_back(ej.angle_deg);
    }
  }
  const Eigen::Index k = regressors.size();
  // p = [speed predictor (k), ln sigma, angle predictor (k), gamma, ln tau]. At point j: the centre of
  // ln speed, its x(z), and the pair the cut's integrals take (angles in radians).
  struct PointLaw {
    double mu, sigma, angle_centre, gamma, tau;
    double speed(double z) const { return std::exp(mu + sigma * z); }
    splash::detail::RisingPair pair(double min_vz) const {
      const double sd = std::hypot(gamma, tau);
      return splash::detail::ejectum_pair(mu, sigma, splash::radians(angle_centre), splash::radians(sd), gamma / sd, min_vz);
    }
  };
  auto law_at = [&](const Eigen::VectorXd& p, std::size_t j) {
    return PointLaw{points.x[j].dot(p.head(k)), std::exp(p[k]), points.x[j].dot(p.segment(k + 1, k)), p[2 * k + 1],
                    std::exp(p[2 * k + 2])};
  };
  const splash::EventLaws& l = out.laws;
  Eigen::VectorXd start(2 * k + 3), step(2 * k + 3);
  start << coefficients_of(l.ln_speed, regressors), std::log(l.ln_speed_sd), coefficients_of(l.ejection_angle_deg, regressors),
      l.speed_angle_correlation * l.ejection_angle_sd_deg,
      std::log(l.ejection_angle_sd_deg * std::sqrt(1.0 - l.speed_angle_correlation * l.speed_angle_correlation));
  step.setConstant(0.5);
  step.head(k).setConstant(0.01);
  step[k] = step[2 * k + 2] = 0.02;
  const LikelihoodFit f = maximise_likelihood(
      [&](const Eigen::VectorXd& p) {
        std::vector<PointLaw> law(points.x.size());
        std::vector<double> log_share(points.x.size());
        for (std::size_t j = 0; j < law.size(); ++j) {
          law[j] = law_at(p, j);
          const double m = splash::detail::rising_fraction(law[j].pair(min_vz), [&](double z) { return law[j].speed(z); });
          if (!(m > 0.0)) return HUGE_VAL;
          log_share[j] = std::log(m);
        }
        double nll = 0.0;
        for (std::size_t i = 0; i < sample.value.size(); ++i) {
          const PointLaw& l = law[sample.point[i]];
          const double z = (sample.value[i] - l.mu) / l.sigma;
          nll += 0.5 * z * z + std::log(l.sigma) -
                 log_truncated_pdf(sample.angle[i], l.angle_centre + l.gamma * z, l.tau, 0.0, 180.0) +
                 log_share[sample.point[i]];
        }
        return nll;
      },
      start, step);
  out.laws.ln_speed = predictor(f.value.head(k), regressors);
  out.ln_speed_se = errors(f.standard_error.head(k), regressors);
  out.laws.ln_speed_sd = std::exp(f.value[k]);
  out.ln_speed_sd_se = out.laws.ln_speed_sd * f.standard_error[k];
  const CorrelatedAngle a = correlated_angle_of(f, k + 1, regressors);
  store_ejection_angle(a, out);
  // Probability transforms given that the ejectum rose: ln speed's by the cut's integral up to it
  // (the whole integral once a point), the angle's on the angles that rise at that speed.
  std::vector<PointLaw> law(points.x.size());
  std::vector<double> total(points.x.size()), u_speed, u_angle;
  for (std::size_t j = 0; j < law.size(); ++j) {
    law[j] = law_at(f.value, j);
    total[j] = splash::detail::rising_integral(law[j].pair(min_vz), [&](double z) { return law[j].speed(z); }, HUGE_VAL);
  }
  for (std::size_t i = 0; i < sample.value.size(); ++i) {
    const std::size_t j = sample.point[i];
    const PointLaw& l = law[j];
    const double z = (sample.value[i] - l.mu) / l.sigma;
    u_speed.push_back(splash::detail::rising_integral(l.pair(min_vz), [&](double t) { return l.speed(t); }, z) / total[j]);
    u_angle.push_back(rising_angle_cdf(sample.angle[i], l.angle_centre + l.gamma * z, l.tau, std::exp(sample.value[i]), min_vz));
  }
  set_goodness(out, ks("ln_speed", std::move(u_speed)));
  set_goodness(out, ks("ejection_angle", std::move(u_angle)));
}

/// Poisson and negative binomial counts around each impact's mean.
void fit_count_family(const std::vector<results::ImpactRecord>& records, EventFit& out) {
  using Point = std::tuple<double, double, double, double>;
  struct Sums {
    double n = 0.0, count = 0.0, left = 0.0;
  };
  std::map<Point, Sums> points;
  auto point_of = [](const results::ImpactRecord& r) { return Point{r.co, r.omega, r.theta_deg, r.fr}; };
  auto left_of = [](const results::ImpactRecord& r) { return r.outcome.rebound ? 1.0 - r.outcome.e * r.outcome.e : 1.0; };
  for (const auto& r : records) {
    Sums& s = points[point_of(r)];
    s.n += 1.0;
    s.count += static_cast<double>(r.outcome.ejecta.size());
    s.left += left_of(r);
  }
  std::vector<double> y, lambda, lambda_point;
  for (const auto& r : records) {
    const Sums& s = points[point_of(r)];
    if (s.count == 0.0) continue;  // a point below its threshold: no information on the spread
    y.push_back(static_cast<double>(r.outcome.ejecta.size()));
    lambda.push_back(std::fmax(1e-9, s.count / s.n * left_of(r) / (s.left / s.n)));
    lambda_point.push_back(s.count / s.n);
  }
  auto poisson_ll = [&](const std::vector<double>& mean) {
    double ll = 0.0;
    for (std::size_t i = 0; i < y.size(); ++i) ll += y[i] * std::log(mean[i]) - mean[i] - std::lgamma(y[i] + 1.0);
    return ll;
  };
  out.aic_poisson = -2.0 * poisson_ll(lambda);
  out.aic_poisson_point_mean = -2.0 * poisson_ll(lambda_point);
  const NegativeLogLikelihood nb = [&](const Eigen::VectorXd& p) {
    const double k = std::exp(p[0]);
    double ll = 0.0;
    for (std::size_t i = 0; i < y.size(); ++i) {
      ll += std::lgamma(y[i] + k) - std::lgamma(k) - std::lgamma(y[i] + 1.0) + k * std::log(k / (k + lambda[i])) +
            y[i] * std::log(lambda[i] / (k + lambda[i]));
    }
    return -ll;
  };
  out.aic_negative_binomial = std::numeric_limits<double>::infinity();
  out.laws.count = splash::CountFamily::poisson;
  try {
    const LikelihoodFit f = maximise_likelihood(nb, Eigen::VectorXd::Constant(1, std::log(10.0)), Eigen::VectorXd::Constant(1, 0.5));
    if (f.value[0] < std::log(1e4)) {  // a larger shape is Poisson to the data's precision
      out.aic_negative_binomial = 2.0 - 2.0 * f.log_likelihood;
      if (out.aic_negative_binomial < out.aic_poisson) {
        out.laws.count = splash::CountFamily::negative_binomial;
        out.laws.count_shape = std::exp(f.value[0]);
        out.count_shape_se = out.laws.count_shape * f.standard_error[0];
      }
    }
  } catch (const FitError&) {
    // The shape ran off to infinity (the counts are not over-dispersed): Poisson.
  }
}

/// A parameter or error the records could not fix (NaN or infinite) must not reach a model file.
void require_finite(const EventFit& f) {
  const splash::EventLaws& l = f.laws;
  std::vector<double> values{l.e_cv, l.rebound_angle_sd_deg, l.e_angle_correlation, l.ln_speed_sd,
                             l.ejection_angle_sd_deg, l.speed_angle_correlation, f.e_cv_se, f.rebound_angle_sd_se,
                             f.e_angle_correlation_se, f.ln_speed_sd_se, f.ejection_angle_sd_se, f.correlation_se,
                             f.count_shape_se};
  for (const splash::LinearPredictor& p : {l.rebound_logit, l.rebound_angle_deg, l.ln_speed, l.ejection_angle_deg}) {
    values.insert(values.end(), {p.c0, p.c_ln_fr, p.c_sin, p.c_cohesion});
  }
  for (const auto& se : {f.rebound_logit_se, f.rebound_angle_se, f.ln_speed_se, f.ejection_angle_se}) {
    values.insert(values.end(), se.begin(), se.end());
  }
  for (double v : values) {
    if (!std::isfinite(v)) throw FitError("the records do not constrain every parameter of the distributions");
  }
}

/// The families that fit each point's own records best (EventFit::speed_family_best, count_family_best).
void compare_families_per_point(const std::vector<results::ImpactRecord>& records, EventFit& out) {
  struct Point {
    std::vector<double> speeds, counts;
  };
  std::map<std::tuple<double, double, double, double>, Point> points;
  for (const auto& r : records) {
    Point& p = points[{r.co, r.omega, r.theta_deg, r.fr}];
    p.counts.push_back(static_cast<double>(r.outcome.ejecta.size()));
    for (const auto& ej : r.outcome.ejecta) p.speeds.push_back(ej.speed);
  }
  for (const auto& [key, p] : points) {
    if (p.speeds.size() >= 100) ++out.speed_family_best[fit_continuous(p.speeds).front().name];
    if (!p.speeds.empty() && p.counts.size() >= 3) ++out.count_family_best[fit_counts(p.counts).front().name];
  }
}

}  // namespace

results::ImpactRecord record_of_event(const splash::SplashEvent& event, double fr, double theta_deg, double co,
                                       double omega) {
  results::ImpactRecord r;
  r.fr = fr;
  r.theta_deg = theta_deg;
  r.co = co;
  r.omega = omega;
  r.outcome.rebound = event.rebound;
  if (event.rebound) {
    r.outcome.e = event.e;
    r.outcome.e_z = event.rebound_velocity.z / (fr * sin_deg(theta_deg));
    r.outcome.rebound_angle_deg = splash::degrees(std::atan2(event.rebound_velocity.z, event.rebound_velocity.x));
  }
  for (const auto& v : event.ejecta) {
    results::Ejectum e;
    e.vx = v.x;
    e.vz = v.z;
    e.speed = std::hypot(v.x, v.z);
    e.angle_deg = splash::degrees(std::atan2(v.z, v.x));
    r.outcome.ejecta.push_back(e);
  }
  return r;
}

EventFit fit_events(const std::vector<results::ImpactRecord>& records, const splash::ReboundLaw& rebound, double omega0,
                    double rise) {
  if (!(rise >= 0.0 && std::isfinite(rise))) throw FitError("the rise cut must be finite and >= 0 (grain diameters)");
  EventFit out;
  const double min_vz = std::sqrt(2.0 * rise);
  std::vector<const results::ImpactRecord*> rebounds;
  Regressors regressors;
  for (const auto& r : records) {
    if (r.fr <= 0.0) throw FitError("an impact with Fr = " + std::to_string(r.fr) + " cannot be fitted (ln Fr)");
    out.ejecta += r.outcome.ejecta.size();
    if (r.outcome.rebound) rebounds.push_back(&r);
    regressors.cohesive = regressors.cohesive || splash::cohesion_covariate(r.co, r.omega) > 0.0;
  }
  out.cohesion_fitted = regressors.cohesive;
  out.impacts = records.size();
  out.rebounds = rebounds.size();
  if (out.rebounds < 30 || out.ejecta < 30) {
    throw FitError("distributions need at least 30 rebounds and 30 ejecta (have " + std::to_string(out.rebounds) +
                   " and " + std::to_string(out.ejecta) + ")");
  }
  fit_rebound_probability(records, regressors, out);
  const ReboundCentre centre{rebound, omega0};
  const std::vector<const results::ImpactRecord*> allowed = rebounds_the_law_allows(rebounds, centre);
  fit_restitution_spread(allowed, centre, out);
  fit_rebound_angle(allowed, centre, regressors, out);
  fit_count_family(records, out);
  compare_families_per_point(records, out);
  // The cut applies only where the DEM's recorded velocities obey it (see the header); then the fit
  // without it starts the joint one.
  for (const auto& r : records) {
    for (const auto& ej : r.outcome.ejecta) out.ejecta_outside_rise += ej.vz < min_vz;
  }
  out.laws.ejecta_rise = out.ejecta_outside_rise <= rise_cut_tolerance * static_cast<double>(out.ejecta) ? rise : 0.0;
  fit_ejecta_velocities(records, regressors, out);
  if (out.laws.ejecta_rise > 0.0) fit_rising_ejecta(records, regressors, min_vz, out);
  require_finite(out);
  return out;
}

}  // namespace fit
