#include "dry_fit.hpp"

#include "impact_fits.hpp"

#include <splash/laws.hpp>
#include <splash/units.hpp>

#include <algorithm>
#include <cmath>

namespace fit {
namespace {

/// Point estimates only (no bootstrap): the values every bootstrap refit recomputes.
struct Point {
  Result rebound, vertical, hinge;
  std::vector<double> angles;
  double alpha = 0.0, alpha_se = 0.0;
};

Point fit_once(const Impacts& impacts) {
  Point out;
  const Impacts rebounds = rebounds_of(impacts);
  out.rebound = fit_restitution(rebounds);
  out.vertical = fit_vertical_restitution(rebounds);
  Hinge hinge = fit_hinge(impacts);
  out.hinge = std::move(hinge.result);
  out.angles = std::move(hinge.angles);
  // Eq. 11: N0(theta) = alpha (1 - e(theta)^2), e from Eq. 8. Generalised least squares with the
  // slopes' full covariance (they share Fr_c, so their errors are correlated), and the uncertainty of
  // e(theta) propagated from the covariance of (A, B) by the delta method.
  const std::size_t k = out.angles.size();
  const Eigen::MatrixXd c_n0 = out.hinge.covariance.block(1, 1, static_cast<Eigen::Index>(k), static_cast<Eigen::Index>(k));
  const Eigen::VectorXd y = out.hinge.value.segment(1, static_cast<Eigen::Index>(k));
  const Eigen::LDLT<Eigen::MatrixXd> c_inv(c_n0);
  auto alpha_for = [&](double A, double B, double* variance) {
    Eigen::VectorXd x(static_cast<Eigen::Index>(k));
    // Eq. 11 with alpha = 1 (the slope per unit alpha), e by Eq. 8, both as the runtime evaluates them.
    const splash::ReboundLaw rebound{A, B, 0.0, 0.0};
    const splash::EjectaLaw per_alpha{0.0, 1.0};
    for (std::size_t j = 0; j < k; ++j) {
      const double e = splash::restitution_mean(rebound, splash::radians(out.angles[j]));
      x[static_cast<Eigen::Index>(j)] = splash::ejecta_slope_cohesionless(per_alpha, e);
    }
    const Eigen::VectorXd cx = c_inv.solve(x);
    const double xcx = x.dot(cx);
    if (variance) *variance = 1.0 / xcx;
    return cx.dot(y) / xcx;
  };
  double var_n0 = 0.0;
  const double A = out.rebound.value[0], B = out.rebound.value[1];
  out.alpha = alpha_for(A, B, &var_n0);
  const double hA = 1e-6, hB = 1e-6;
  const Eigen::Vector2d grad((alpha_for(A + hA, B, nullptr) - alpha_for(A - hA, B, nullptr)) / (2 * hA),
                             (alpha_for(A, B + hB, nullptr) - alpha_for(A, B - hB, nullptr)) / (2 * hB));
  out.alpha_se = std::sqrt(var_n0 + grad.dot(out.rebound.covariance * grad));
  return out;
}

std::vector<double> flatten(const Point& p) {
  std::vector<double> v{p.rebound.value[0], p.rebound.value[1], p.vertical.value[0], p.vertical.value[1], p.alpha};
  for (Eigen::Index i = 0; i < p.hinge.value.size(); ++i) v.push_back(p.hinge.value[i]);
  return v;
}

}  // namespace

DryFit fit_dry(const std::vector<results::ImpactRecord>& impacts, int bootstrap, std::uint64_t seed) {
  const Impacts all = all_of(impacts);
  const Point best = fit_once(all);
  int kept = 0;
  const std::vector<double> sd =
      bootstrap_spread(all, bootstrap, seed, [](const Impacts& sample) { return flatten(fit_once(sample)); }, &kept);
  auto spread = [&](std::size_t j) { return j < sd.size() ? sd[j] : 0.0; };

  DryFit out;
  out.impacts = impacts.size();
  out.rebounds = static_cast<std::size_t>(std::count_if(impacts.begin(), impacts.end(), [](const auto& r) { return r.outcome.rebound; }));
  out.bootstrap_samples = kept;
  out.A = {best.rebound.value[0], best.rebound.standard_error[0], spread(0)};
  out.B = {best.rebound.value[1], best.rebound.standard_error[1], spread(1)};
  out.A_z = {best.vertical.value[0], best.vertical.standard_error[0], spread(2)};
  out.B_z = {best.vertical.value[1], best.vertical.standard_error[1], spread(3)};
  out.alpha = {best.alpha, best.alpha_se, spread(4)};
  out.fr_c = {best.hinge.value[0], best.hinge.standard_error[0], spread(5)};
  for (std::size_t k = 0; k < best.angles.size(); ++k) {
    const auto i = static_cast<Eigen::Index>(1 + k);
    out.slopes.push_back({best.angles[k], {best.hinge.value[i], best.hinge.standard_error[i], spread(5 + 1 + k)}});
  }
  return out;
}

}  // namespace fit
