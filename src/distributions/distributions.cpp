#include <splash/distributions.hpp>
#include <splash/errors.hpp>

#include "distribution_checks.hpp"
#include "validate.hpp"

#include <boost/math/distributions/exponential.hpp>
#include <boost/math/distributions/lognormal.hpp>
#include <boost/math/distributions/negative_binomial.hpp>
#include <boost/math/distributions/normal.hpp>
#include <boost/math/distributions/poisson.hpp>

#include <cmath>
#include <string>

namespace splash {
namespace {

using detail::check;
using detail::check_p;
using detail::check_x;

namespace bm = boost::math;
// Parameters are checked before Boost sees them; what remains (an overflow in a far tail) returns an
// infinity or zero rather than throwing. Discrete quantiles are computed here (smallest k with
// cdf(k) >= p), so Boost's are asked for the real-valued quantile.
using Policy = bm::policies::policy<bm::policies::overflow_error<bm::policies::ignore_error>,
                                    bm::policies::underflow_error<bm::policies::ignore_error>,
                                    bm::policies::discrete_quantile<bm::policies::real>>;
using BoostNormal = bm::normal_distribution<double, Policy>;

constexpr double inf = std::numeric_limits<double>::infinity();

BoostNormal boost_of(const Normal& d) { return BoostNormal(d.mean, d.sd); }
bm::lognormal_distribution<double, Policy> boost_of(const LogNormal& d) { return {d.mu, d.sigma}; }
bm::exponential_distribution<double, Policy> boost_of(const Exponential& d) { return bm::exponential_distribution<double, Policy>(1.0 / d.mean); }
bm::poisson_distribution<double, Policy> boost_of(const Poisson& d) { return bm::poisson_distribution<double, Policy>(d.mean); }
/// Failures before `shape` successes of probability shape / (shape + mean): mean `mean`.
bm::negative_binomial_distribution<double, Policy> boost_of(const NegativeBinomial& d) {
  return {d.shape, d.shape / (d.shape + d.mean)};
}

// ---- the truncated normal, from the standard normal's tails ---------------------------------------

/// The standardised bounds and the mass Z between them, computed on the side where it does not cancel.
struct Truncation {
  double a, b;  // (lo - mu) / sigma, (hi - mu) / sigma
  double mass;  // Phi(b) - Phi(a)
  bool upper;   // a > 0: work with upper tails Q = 1 - Phi
};

const BoostNormal standard{0.0, 1.0};

double Phi(double z) { return std::isinf(z) ? (z > 0 ? 1.0 : 0.0) : bm::cdf(standard, z); }
double Q(double z) { return std::isinf(z) ? (z > 0 ? 0.0 : 1.0) : bm::cdf(bm::complement(standard, z)); }
double phi(double z) { return std::isinf(z) ? 0.0 : bm::pdf(standard, z); }
/// z phi(z), which tends to 0 at infinite z.
double z_phi(double z) { return std::isinf(z) ? 0.0 : z * bm::pdf(standard, z); }

Truncation truncation(const TruncatedNormal& d) {
  Truncation t{(d.lo - d.mu) / d.sigma, (d.hi - d.mu) / d.sigma, 0.0, false};
  t.upper = t.a > 0.0;
  t.mass = t.upper ? Q(t.a) - Q(t.b) : Phi(t.b) - Phi(t.a);
  if (!(t.mass > 0.0)) {
    detail::throw_invalid("TruncatedNormal.lo", -1, d.lo,
                          "leaves no probability between lo and hi (more than ~37 sigma from mu)");
  }
  return t;
}

/// The smallest whole k >= 0 with cdf(k) >= p, from the real-valued quantile as a start.
template <class Dist>
double discrete_quantile(const Dist& d, double p) {
  if (p == 0.0) return 0.0;
  if (p == 1.0) return inf;
  double k = std::floor(bm::quantile(d, p));
  if (!(k >= 0.0)) k = 0.0;
  while (k > 0.0 && bm::cdf(d, k - 1.0) >= p) k -= 1.0;
  while (bm::cdf(d, k) < p) k += 1.0;
  return k;
}

bool whole(double x) { return x >= 0.0 && std::floor(x) == x; }

}  // namespace

// ---- normal -----------------------------------------------------------------------------------------
double pdf(const Normal& d, double x) { check(d); check_x(x); return std::isinf(x) ? 0.0 : bm::pdf(boost_of(d), x); }
double cdf(const Normal& d, double x) {
  check(d);
  check_x(x);
  return std::isinf(x) ? (x > 0 ? 1.0 : 0.0) : bm::cdf(boost_of(d), x);
}
double quantile(const Normal& d, double p) {
  check(d);
  check_p(p);
  if (p == 0.0 || p == 1.0) return p == 0.0 ? -inf : inf;
  return bm::quantile(boost_of(d), p);
}
double mean(const Normal& d) { check(d); return d.mean; }
double variance(const Normal& d) { check(d); return d.sd * d.sd; }

// ---- truncated normal -------------------------------------------------------------------------------
double pdf(const TruncatedNormal& d, double x) {
  check(d);
  check_x(x);
  const Truncation t = truncation(d);
  if (x < d.lo || x > d.hi) return 0.0;
  return phi((x - d.mu) / d.sigma) / (d.sigma * t.mass);
}
double cdf(const TruncatedNormal& d, double x) {
  check(d);
  check_x(x);
  const Truncation t = truncation(d);
  if (x <= d.lo) return 0.0;
  if (x >= d.hi) return 1.0;
  const double z = (x - d.mu) / d.sigma;
  const double c = t.upper ? (Q(t.a) - Q(z)) / t.mass : (Phi(z) - Phi(t.a)) / t.mass;
  return std::fmin(1.0, std::fmax(0.0, c));
}
double quantile(const TruncatedNormal& d, double p) {
  check(d);
  check_p(p);
  const Truncation t = truncation(d);
  if (p == 0.0) return d.lo;
  if (p == 1.0) return d.hi;
  double z;
  if (t.upper) {
    z = bm::quantile(bm::complement(standard, Q(t.a) - p * t.mass));
  } else {
    z = bm::quantile(standard, Phi(t.a) + p * t.mass);
  }
  return std::fmin(d.hi, std::fmax(d.lo, d.mu + d.sigma * z));
}
double mean(const TruncatedNormal& d) {
  check(d);
  const Truncation t = truncation(d);
  return d.mu + d.sigma * (phi(t.a) - phi(t.b)) / t.mass;
}
double variance(const TruncatedNormal& d) {
  check(d);
  const Truncation t = truncation(d);
  const double shift = (phi(t.a) - phi(t.b)) / t.mass;
  return d.sigma * d.sigma * (1.0 + (z_phi(t.a) - z_phi(t.b)) / t.mass - shift * shift);
}

// ---- log-normal and exponential ---------------------------------------------------------------------
double pdf(const LogNormal& d, double x) { check(d); check_x(x); return x <= 0.0 || std::isinf(x) ? 0.0 : bm::pdf(boost_of(d), x); }
double cdf(const LogNormal& d, double x) {
  check(d);
  check_x(x);
  return x <= 0.0 ? 0.0 : std::isinf(x) ? 1.0 : bm::cdf(boost_of(d), x);
}
double quantile(const LogNormal& d, double p) {
  check(d);
  check_p(p);
  return p == 0.0 ? 0.0 : p == 1.0 ? inf : bm::quantile(boost_of(d), p);
}
double mean(const LogNormal& d) { check(d); return bm::mean(boost_of(d)); }
double variance(const LogNormal& d) { check(d); return bm::variance(boost_of(d)); }

double pdf(const Exponential& d, double x) { check(d); check_x(x); return x < 0.0 || std::isinf(x) ? 0.0 : bm::pdf(boost_of(d), x); }
double cdf(const Exponential& d, double x) {
  check(d);
  check_x(x);
  return x <= 0.0 ? 0.0 : std::isinf(x) ? 1.0 : bm::cdf(boost_of(d), x);
}
double quantile(const Exponential& d, double p) {
  check(d);
  check_p(p);
  return p == 1.0 ? inf : bm::quantile(boost_of(d), p);
}
double mean(const Exponential& d) { check(d); return d.mean; }
double variance(const Exponential& d) { check(d); return d.mean * d.mean; }

// ---- counts: Poisson and negative binomial alike, a mean of 0 being the count 0 with certainty -------
namespace {

template <class Counts>
double count_pdf(const Counts& d, double x) {
  check(d);
  check_x(x);
  if (!whole(x) || std::isinf(x)) return 0.0;
  if (d.mean == 0.0) return x == 0.0 ? 1.0 : 0.0;
  return bm::pdf(boost_of(d), x);
}

template <class Counts>
double count_cdf(const Counts& d, double x) {
  check(d);
  check_x(x);
  if (x < 0.0) return 0.0;
  if (d.mean == 0.0 || std::isinf(x)) return 1.0;
  return bm::cdf(boost_of(d), std::floor(x));
}

template <class Counts>
double count_quantile(const Counts& d, double p) {
  check(d);
  check_p(p);
  return d.mean == 0.0 ? 0.0 : discrete_quantile(boost_of(d), p);
}

}  // namespace

double pdf(const Poisson& d, double x) { return count_pdf(d, x); }
double cdf(const Poisson& d, double x) { return count_cdf(d, x); }
double quantile(const Poisson& d, double p) { return count_quantile(d, p); }
double mean(const Poisson& d) { check(d); return d.mean; }
double variance(const Poisson& d) { check(d); return d.mean; }

double pdf(const NegativeBinomial& d, double x) { return count_pdf(d, x); }
double cdf(const NegativeBinomial& d, double x) { return count_cdf(d, x); }
double quantile(const NegativeBinomial& d, double p) { return count_quantile(d, p); }
double mean(const NegativeBinomial& d) { check(d); return d.mean; }
double variance(const NegativeBinomial& d) { check(d); return d.mean + d.mean * d.mean / d.shape; }

}  // namespace splash
