// The checks every distribution family must pass, shared by the families' own tests
// (test_distributions.cpp) and the families of every shipped model's splash events (test_event.cpp):
// cdf(quantile(p)) = p, the density integrates to 1, mean and variance equal the integrals of x and
// (x - mean)^2 against the density (Boost.Math quadrature; sums for the counts).
#ifndef SPLASH_TESTS_FAMILY_CHECKS_HPP
#define SPLASH_TESTS_FAMILY_CHECKS_HPP

#include <splash/distributions.hpp>

#include <boost/math/quadrature/exp_sinh.hpp>
#include <boost/math/quadrature/sinh_sinh.hpp>
#include <boost/math/quadrature/tanh_sinh.hpp>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <numbers>
#include <vector>

namespace family_checks {

inline constexpr double inf = std::numeric_limits<double>::infinity();
using std::numbers::pi;
inline const std::vector<double> probabilities{1e-9, 1e-4, 0.01, 0.1, 0.25, 0.5, 0.75, 0.9, 0.99, 1 - 1e-4, 1 - 1e-9};

/// Integral of f over [lo, hi], either end possibly infinite.
inline double integrate(const std::function<double(double)>& f, double lo, double hi) {
  if (std::isinf(lo) && std::isinf(hi)) return boost::math::quadrature::sinh_sinh<double>().integrate(f);
  if (std::isinf(hi)) return boost::math::quadrature::exp_sinh<double>().integrate([&](double x) { return f(x); }, lo, hi);
  if (std::isinf(lo)) return boost::math::quadrature::exp_sinh<double>().integrate([&](double x) { return f(-x); }, -hi, inf);
  return boost::math::quadrature::tanh_sinh<double>().integrate(f, lo, hi);
}

template <class D>
void expect_continuous_family(const D& d, double lo, double hi, const char* name) {
  SCOPED_TRACE(name);
  for (double p : probabilities) {
    const double x = splash::quantile(d, p);
    EXPECT_NEAR(splash::cdf(d, x), p, 1e-12 + 1e-9 * std::min(p, 1 - p)) << "p = " << p;
  }
  auto density = [&](double x) { return splash::pdf(d, x); };
  EXPECT_NEAR(integrate(density, lo, hi), 1.0, 1e-9);
  const double m = splash::mean(d);
  EXPECT_NEAR(integrate([&](double x) { return x * splash::pdf(d, x); }, lo, hi), m, 1e-9 * (1 + std::abs(m)));
  const double v = splash::variance(d);
  EXPECT_NEAR(integrate([&](double x) { return (x - m) * (x - m) * splash::pdf(d, x); }, lo, hi), v, 1e-8 * v);
  EXPECT_EQ(splash::cdf(d, lo), 0.0);
  EXPECT_EQ(splash::cdf(d, hi), 1.0);
}

template <class D>
void expect_count_family(const D& d, const char* name) {
  SCOPED_TRACE(name);
  for (double p : probabilities) {
    const double k = splash::quantile(d, p);
    EXPECT_EQ(k, std::floor(k));
    EXPECT_GE(splash::cdf(d, k), p) << "p = " << p;  // the smallest k with cdf(k) >= p
    if (k > 0) {
      EXPECT_LT(splash::cdf(d, k - 1), p) << "p = " << p;
    }
  }
  double total = 0, first = 0, second = 0;
  for (double k = 0; k < 10000; ++k) {  // until the tail is below 1e-16 (after k = 0 for a zero mean)
    const double pk = splash::pdf(d, k);
    total += pk;
    first += k * pk;
    second += k * k * pk;
    if (splash::cdf(d, k) >= 1 - 1e-16) break;
  }
  const double m = splash::mean(d);
  EXPECT_NEAR(total, 1.0, 1e-12);
  EXPECT_NEAR(first, m, 1e-10 * (1 + m));
  EXPECT_NEAR(second - first * first, splash::variance(d), 1e-9 * (1 + splash::variance(d)));
  EXPECT_EQ(splash::pdf(d, 2.5), 0.0);  // counts are whole numbers
  EXPECT_NEAR(splash::cdf(d, 2.5), splash::cdf(d, 2.0), 0.0);
}

}  // namespace family_checks

#endif
