// The distribution families (include/splash/distributions.hpp), each over several parameter sets:
// the checks of family_checks.hpp, closed forms where they are known, and the errors of bad
// parameters.
#include <splash/distributions.hpp>
#include <splash/errors.hpp>

#include "family_checks.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>
#include <vector>

namespace {

using family_checks::expect_continuous_family;
using family_checks::expect_count_family;
using family_checks::inf;
using family_checks::pi;

TEST(Distributions, NormalFamily) {
  for (const splash::Normal d : {splash::Normal{0, 1}, splash::Normal{0.6, 0.18}, splash::Normal{-40, 25}}) {
    expect_continuous_family(d, -inf, inf, "Normal");
  }
}

TEST(Distributions, TruncatedNormalFamily) {
  // A restitution coefficient (mean 0.6, spread 0.2 in [0, 1]), a one-sided and a far-tail truncation.
  for (const splash::TruncatedNormal d : {splash::TruncatedNormal{0.6, 0.2, 0.0, 1.0}, splash::TruncatedNormal{0, 1, 0, inf},
                                          splash::TruncatedNormal{0, 1, 6.0, 9.0}, splash::TruncatedNormal{45, 30, 0, 180}}) {
    expect_continuous_family(d, d.lo, d.hi, "TruncatedNormal");
  }
  // The half-normal: mean sqrt(2/pi), variance 1 - 2/pi.
  const splash::TruncatedNormal half{0, 1, 0, inf};
  EXPECT_NEAR(splash::mean(half), std::sqrt(2 / pi), 1e-15);
  EXPECT_NEAR(splash::variance(half), 1 - 2 / pi, 1e-15);
  // Far in the upper tail (6 to 9 sigma): computed from upper tails, no cancellation.
  EXPECT_GT(splash::quantile(splash::TruncatedNormal{0, 1, 6, 9}, 0.5), 6.0);
  EXPECT_LT(splash::quantile(splash::TruncatedNormal{0, 1, 6, 9}, 0.5), 6.2);
}

TEST(Distributions, LogNormalAndExponentialFamilies) {
  // Ejecta speeds of the DEM: log-speed spread about 0.5 around a median of about 3.5 sqrt(g d).
  for (const splash::LogNormal d : {splash::LogNormal{std::log(3.5), 0.5}, splash::LogNormal{0, 1}, splash::LogNormal{2, 0.1}}) {
    expect_continuous_family(d, 0.0, inf, "LogNormal");
    EXPECT_NEAR(splash::mean(d), std::exp(d.mu + d.sigma * d.sigma / 2), 1e-12 * splash::mean(d));
  }
  for (const splash::Exponential d : {splash::Exponential{1}, splash::Exponential{4.2}}) {
    expect_continuous_family(d, 0.0, inf, "Exponential");
    EXPECT_NEAR(splash::quantile(d, 0.5), d.mean * std::log(2.0), 1e-14 * d.mean);
  }
}

TEST(Distributions, CountFamilies) {
  for (const splash::Poisson d : {splash::Poisson{0.3}, splash::Poisson{5}, splash::Poisson{40.7}}) {
    expect_count_family(d, "Poisson");
  }
  // Over-dispersed counts: variance = mean + mean^2 / shape.
  for (const splash::NegativeBinomial d : {splash::NegativeBinomial{5, 2}, splash::NegativeBinomial{18.7, 8}}) {
    expect_count_family(d, "NegativeBinomial");
    EXPECT_DOUBLE_EQ(splash::variance(d), d.mean + d.mean * d.mean / d.shape);
  }
  // A mean of zero (below the ejection threshold) is the count 0 with certainty.
  EXPECT_EQ(splash::pdf(splash::Poisson{0}, 0), 1.0);
  EXPECT_EQ(splash::quantile(splash::Poisson{0}, 0.99), 0.0);
  EXPECT_EQ(splash::cdf(splash::NegativeBinomial{0, 3}, 0), 1.0);
}

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const splash::Error& e) {
    return e.what();
  }
  return "";
}

TEST(Distributions, BadParametersNameTheFamilyAndTheRule) {
  EXPECT_EQ(error_of([] { splash::pdf(splash::Normal{0, -1}, 0); }), "Normal.sd = -1 is invalid: must be finite and > 0");
  EXPECT_EQ(error_of([] { splash::mean(splash::TruncatedNormal{0, 1, 1, 1}); }),
            "TruncatedNormal.lo = 1 is invalid: must be below hi");
  EXPECT_EQ(error_of([] { splash::quantile(splash::Exponential{2}, 1.5); }),
            "p = 1.5 is invalid: a probability must be in [0, 1]");
  EXPECT_EQ(error_of([] { splash::cdf(splash::Poisson{-1}, 0); }), "Poisson.mean = -1 is invalid: must be finite and >= 0");
  EXPECT_EQ(error_of([] { splash::pdf(splash::LogNormal{0, 1}, std::nan("")); }), "x = nan is invalid: must not be NaN");
  EXPECT_NE(error_of([] { splash::mean(splash::TruncatedNormal{0, 1, 50, 60}); }).find("leaves no probability"), std::string::npos);
}

}  // namespace
