#include "family_fit.hpp"

#include "least_squares.hpp"
#include "maximum_likelihood.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace fit {
namespace {

double mean_of(const std::vector<double>& x) { return std::accumulate(x.begin(), x.end(), 0.0) / static_cast<double>(x.size()); }

double variance_of(const std::vector<double>& x, double m) {
  double ss = 0.0;
  for (double v : x) ss += (v - m) * (v - m);
  return ss / static_cast<double>(x.size());  // the maximum-likelihood (biased) variance
}

/// sup |F_n - F| over the sorted sample; ties (counts) jump at once.
template <class D>
double ks_distance(const D& d, std::vector<double> x) {
  std::sort(x.begin(), x.end());
  const auto n = static_cast<double>(x.size());
  double gap = 0.0;
  for (std::size_t i = 0; i < x.size();) {
    std::size_t j = i;
    while (j < x.size() && x[j] == x[i]) ++j;
    const double f = splash::cdf(d, x[i]);
    const double below = std::floor(x[i]) == x[i] ? splash::cdf(d, x[i] - 1.0) : f;  // a count's cdf just below it
    gap = std::max({gap, std::abs(static_cast<double>(j) / n - f), std::abs(static_cast<double>(i) / n - below)});
    i = j;
  }
  return gap;
}

template <class D>
FamilyFit finish(const std::string& name, const D& d, int k, const std::vector<double>& x) {
  FamilyFit f;
  f.name = name;
  f.family = d;
  f.parameters = k;
  for (double v : x) f.log_likelihood += std::log(splash::pdf(d, v));
  f.aic = 2.0 * k - 2.0 * f.log_likelihood;
  f.ks_distance = ks_distance(d, x);
  return f;
}

void by_aic(std::vector<FamilyFit>& fits) {
  std::sort(fits.begin(), fits.end(), [](const FamilyFit& a, const FamilyFit& b) { return a.aic < b.aic; });
}

/// Log-likelihood of counts under NegativeBinomial{mean, shape}, for the shape's one-dimensional search.
double nb_log_likelihood(const std::vector<double>& x, double m, double shape) {
  double ll = 0.0;
  for (double v : x) ll += std::log(splash::pdf(splash::NegativeBinomial{m, shape}, v));
  return ll;
}

}  // namespace

std::vector<FamilyFit> fit_continuous(const std::vector<double>& values) {
  if (values.size() < 3) throw FitError("a distribution fit needs at least 3 values, got " + std::to_string(values.size()));
  const double m = mean_of(values), v = variance_of(values, m);
  if (!(v > 0.0)) throw FitError("a distribution fit needs values that differ");
  std::vector<FamilyFit> fits{finish("normal", splash::Normal{m, std::sqrt(v)}, 2, values)};
  if (std::all_of(values.begin(), values.end(), [](double x) { return x > 0.0; })) {
    std::vector<double> logs(values.size());
    std::transform(values.begin(), values.end(), logs.begin(), [](double x) { return std::log(x); });
    const double lm = mean_of(logs), lv = variance_of(logs, lm);
    if (lv > 0.0) fits.push_back(finish("lognormal", splash::LogNormal{lm, std::sqrt(lv)}, 2, values));
    fits.push_back(finish("exponential", splash::Exponential{m}, 1, values));
  }
  by_aic(fits);
  return fits;
}

std::vector<FamilyFit> fit_counts(const std::vector<double>& counts) {
  if (counts.size() < 3) throw FitError("a count fit needs at least 3 values, got " + std::to_string(counts.size()));
  for (double c : counts) {
    if (!(c >= 0.0 && std::floor(c) == c)) throw FitError("counts must be whole numbers >= 0, got " + std::to_string(c));
  }
  const double m = mean_of(counts), v = variance_of(counts, m);
  std::vector<FamilyFit> fits{finish("poisson", splash::Poisson{m}, 1, counts)};
  if (m > 0.0 && v > m) {
    // The mean's maximum-likelihood estimate is the sample mean; the shape's, from the moment estimate
    // m^2 / (v - m), by the fits' maximum likelihood in log(shape). A shape the counts do not constrain
    // (a Hessian that is not positive) leaves Poisson alone.
    try {
      const LikelihoodFit f = maximise_likelihood(
          [&](const Eigen::VectorXd& p) { return -nb_log_likelihood(counts, m, std::exp(p[0])); },
          Eigen::VectorXd::Constant(1, std::log(m * m / (v - m))), Eigen::VectorXd::Constant(1, 0.5));
      fits.push_back(finish("negative_binomial", splash::NegativeBinomial{m, std::exp(f.value[0])}, 2, counts));
    } catch (const FitError&) {
    }
  }
  by_aic(fits);
  return fits;
}

}  // namespace fit
