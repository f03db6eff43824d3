#include "packing_spread.hpp"

#include "point_means.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <tuple>
#include <utility>

namespace fit {
namespace {

/// v ~ b m + c m^2 with b, c >= 0, by weighted least squares: the weights are 1 / (m + 0.3)^2, relative
/// to the mean (floored at a third of a grain, so that the points with next to no ejecta do not decide
/// it), and a coefficient the free fit drives below 0 is held at 0 and the other refitted.
std::pair<double, double> fit_variance(const std::vector<std::pair<double, double>>& mean_variance) {
  double smm = 0, smq = 0, sqq = 0, svm = 0, svq = 0;  // m, q = m^2, each weighted
  for (const auto& [m, v] : mean_variance) {
    const double w = 1.0 / ((m + 0.3) * (m + 0.3)), q = m * m;
    smm += w * m * m;
    smq += w * m * q;
    sqq += w * q * q;
    svm += w * v * m;
    svq += w * v * q;
  }
  const double det = smm * sqq - smq * smq;
  if (det > 1e-12 * smm * sqq) {
    const double b = (svm * sqq - svq * smq) / det, c = (svq * smm - svm * smq) / det;
    if (b >= 0.0 && c >= 0.0) return {b, c};
  }
  const double b = smm > 0.0 ? svm / smm : 0.0, c = sqq > 0.0 ? svq / sqq : 0.0;
  // One term alone: the one that leaves the smaller weighted sum of squares.
  double rb = 0.0, rc = 0.0;
  for (const auto& [m, v] : mean_variance) {
    const double w = 1.0 / ((m + 0.3) * (m + 0.3));
    rb += w * (v - std::max(b, 0.0) * m) * (v - std::max(b, 0.0) * m);
    rc += w * (v - std::max(c, 0.0) * m * m) * (v - std::max(c, 0.0) * m * m);
  }
  return rb <= rc ? std::pair{std::max(b, 0.0), 0.0} : std::pair{0.0, std::max(c, 0.0)};
}

/// The spread's forms from the method of moments' excess variances: N_ej's (mean, excess) pairs fitted
/// as b m + c m^2, and e's and e_z's summed excesses over `e_points` points as standard deviations.
void set_forms(PackingSpread& out, const std::vector<std::pair<double, double>>& n_ej, double e_excess, double ez_excess,
               std::size_t e_points) {
  if (!n_ej.empty()) {
    const auto [poisson, relative_squared] = fit_variance(n_ej);
    out.n_ej_poisson = poisson;
    out.n_ej_relative = std::sqrt(relative_squared);
  }
  if (e_points > 0) {
    out.e = std::sqrt(std::max(0.0, e_excess / static_cast<double>(e_points)));
    out.ez = std::sqrt(std::max(0.0, ez_excess / static_cast<double>(e_points)));
  }
}

}  // namespace

PackingSpread packing_spread(const std::vector<results::ImpactRecord>& records) {
  std::vector<const results::ImpactRecord*> all;
  for (const auto& r : records) all.push_back(&r);
  // Each point's packings' means, by (Co, Omega, theta, Fr).
  std::map<std::tuple<double, double, double, double>, std::vector<const PointSums*>> by_point;
  const std::map<PointKey, PointSums> points = points_of(all, false);
  for (const auto& [key, sums] : points) {
    by_point[{std::get<1>(key), std::get<2>(key), std::get<3>(key), std::get<4>(key)}].push_back(&sums);
  }
  // Per point two packings or more share: the variance of the packings' means less their mean
  // variance (what the impacts alone would give), with the mean of the means.
  std::vector<std::pair<double, double>> n_ej;
  double e_between = 0.0, ez_between = 0.0;
  std::size_t e_points = 0;
  PackingSpread out;
  for (const auto& [point, packings] : by_point) {
    if (packings.size() < 2) continue;
    auto between = [&](Sums PointSums::*q) {
      Sums means;
      double within = 0.0;
      for (const PointSums* p : packings) {
        means.add((p->*q).mean());
        const double se = (p->*q).se();
        within += std::isfinite(se) ? se * se : 0.0;
      }
      const double k = static_cast<double>(packings.size());
      return std::pair{means.mean(), means.se() * means.se() * k - within / k};
    };
    n_ej.push_back(between(&PointSums::n_ej));
    ++out.points;
    const bool rebounds = std::all_of(packings.begin(), packings.end(), [](const PointSums* p) { return p->e.n >= 2; });
    if (rebounds) {
      e_between += between(&PointSums::e).second;
      ez_between += between(&PointSums::ez).second;
      ++e_points;
    }
  }
  set_forms(out, n_ej, e_between, ez_between, e_points);
  return out;
}

PackingSpread law_misfit(const std::vector<results::ImpactRecord>& records, const PackingSpread& spread, const PointLaw& law) {
  std::vector<const results::ImpactRecord*> all;
  for (const auto& r : records) all.push_back(&r);
  std::vector<std::pair<double, double>> n_ej;
  double e_excess = 0.0, ez_excess = 0.0;
  std::size_t e_points = 0;
  PackingSpread out;
  for (const auto& [key, sums] : points_of(all, true)) {
    const auto [co, omega, theta_deg, fr] = std::tuple{std::get<1>(key), std::get<2>(key), std::get<3>(key), std::get<4>(key)};
    const std::array<double, 3> predicted = law(co, omega, theta_deg, fr);
    const double k = static_cast<double>(sums.packings.size());
    // A point without two impacts' scatter (every impact ejected the same) has its Poisson variance.
    const double se = sums.n_ej.se(), impacts = static_cast<double>(sums.n_ej.n);
    const double own = std::isfinite(se) && se > 0.0 ? se * se : predicted[0] / impacts;
    const double r = sums.n_ej.mean() - predicted[0];
    n_ej.push_back({predicted[0], r * r - own - spread.n_ej_variance(predicted[0]) / k});
    ++out.points;
    if (sums.e.n >= 2) {
      const double re = sums.e.mean() - predicted[1], rz = sums.ez.mean() - predicted[2];
      e_excess += re * re - sums.e.se() * sums.e.se() - spread.e * spread.e / k;
      ez_excess += rz * rz - sums.ez.se() * sums.ez.se() - spread.ez * spread.ez / k;
      ++e_points;
    }
  }
  set_forms(out, n_ej, e_excess, ez_excess, e_points);
  return out;
}

}  // namespace fit
