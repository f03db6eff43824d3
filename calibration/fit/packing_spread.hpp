// How far one packing's point mean strays from the mean over packings, beyond its own standard error:
// the spread a model's bed band adds to its mean band (Model::uncertainty_bands), estimated by the
// method of moments over the points that two packings or more share (the between-packing variance
// less the within).
#ifndef FIT_PACKING_SPREAD_HPP
#define FIT_PACKING_SPREAD_HPP

#include "results/records.hpp"

#include <array>
#include <functional>
#include <vector>

namespace fit {

/// The variance of one packing's mean N_ej about the mean over packings is n_ej_poisson N_ej +
/// (n_ej_relative N_ej)^2: on this project's wet beds it grows like N_ej itself (near the threshold
/// packings differ by half their mean, far above it by a tenth). For e and e_z: standard deviations.
struct PackingSpread {
  double n_ej_relative = 0.0, n_ej_poisson = 0.0;
  double e = 0.0, ez = 0.0;
  std::size_t points = 0;  ///< points it was estimated from
  double n_ej_variance(double n_ej) const { return n_ej_poisson * n_ej + n_ej_relative * n_ej_relative * n_ej * n_ej; }
};

/// The spread over the records' packings (zero for one packing).
PackingSpread packing_spread(const std::vector<results::ImpactRecord>& records);

/// The fitted law's means (N_ej, e, e_z) at a point (Co, Omega, theta in degrees, Fr).
using PointLaw = std::function<std::array<double, 3>(double co, double omega, double theta_deg, double fr)>;

/// How far the mean over packings at a point strays from the fitted law, beyond what the point's own
/// errors give (its standard error, and the packings' spread over the root of the packings behind it):
/// the law's misfit, in the spread's forms (variance b N_ej + (a N_ej)^2; sds for e, e_z), by the method
/// of moments over the records' points pooled over packings. The mean band adds it to the parameters'
/// covariance (docs/theory.md, "Two bands"): the covariance assumes the law's form is right, and a bed
/// it was not fitted on shows where the form is not.
PackingSpread law_misfit(const std::vector<results::ImpactRecord>& records, const PackingSpread& spread, const PointLaw& law);

}  // namespace fit

#endif
