// Maximum likelihood (calibration/fit/maximum_likelihood): the standard errors written into model files.
#include "fit/maximum_likelihood.hpp"

#include <splash/sampling.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace {

TEST(MaximumLikelihood, StandardErrorsSurviveSmallRoughnessOfTheLikelihood) {
  // A normal sample's (mu, ln sigma), whose standard errors are sigma / sqrt(n) and 1 / sqrt(2 n), with
  // a ripple of 1e-6 in -ln L at a scale of 1e-5 in each parameter: what the kinks and nodes of a
  // quadrature inside a likelihood look like (the rise cut's, src/internal/rise_cut.hpp). Differences of
  // 1e-3 of the caller's step, the Newton steps' width, saw the ripple's curvature and moved the
  // errors by percents; a tenth of a standard error does not. Bound: 1 %.
  const int n = 2000;
  splash::Generator g(11);
  std::vector<double> x(n);
  for (double& v : x) v = splash::sample(splash::Normal{3.0, 0.5}, g);
  const fit::NegativeLogLikelihood nll = [&](const Eigen::VectorXd& p) {
    const double sigma = std::exp(p[1]);
    double sum = n * p[1];
    for (const double v : x) sum += 0.5 * (v - p[0]) * (v - p[0]) / (sigma * sigma);
    return sum + 1e-6 * (std::sin(1e5 * p[0]) + std::sin(1e5 * p[1]));
  };
  const fit::LikelihoodFit f =
      fit::maximise_likelihood(nll, Eigen::Vector2d{2.9, std::log(0.6)}, Eigen::Vector2d{0.1, 0.1});
  const double sigma = std::exp(f.value[1]);
  EXPECT_NEAR(f.standard_error[0], sigma / std::sqrt(n), 0.01 * sigma / std::sqrt(n));
  EXPECT_NEAR(f.standard_error[1], 1.0 / std::sqrt(2.0 * n), 0.01 / std::sqrt(2.0 * n));
}

}  // namespace
